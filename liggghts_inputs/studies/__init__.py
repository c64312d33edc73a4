"""The studies beyond the thesis's figures, each planning its runs from its config part.

- :mod:`liggghts_inputs.studies.ledger`   -- the gap ledger (config/ledger.yaml, docs/ledger.md)
- :mod:`liggghts_inputs.studies.fouling`  -- the fouling study (config/fouling.yaml, docs/fouling.md)
- :mod:`liggghts_inputs.studies.friction` -- friction, adhesion and spin switched on the nylon beds
"""
