"""The studies, each a module of the same small interface.

A study's module says what the study makes, :func:`targets` (its tables and figures: what its
command builds), and holds or names its plans: the checked definitions of the runs its targets need
(a collision, a settling, an impact), and which runs each table reads. The Snakefile's command rules
are the studies' targets: ``all`` (`make figures`) the thesis's, ``studies`` the ledger's and the
fouling study's, ``mechanisms`` the mechanism study's, ``history`` the bed-history study's; each
study's rules file (rules/) holds its rules. How to add one: docs/extending.md.

- :mod:`liggghts_inputs.studies.thesis`     -- the thesis's own study (plans: liggghts_inputs.config.Settings)
- :mod:`liggghts_inputs.studies.friction`   -- friction, adhesion and spin switched on the nylon beds
- :mod:`liggghts_inputs.studies.ledger`     -- the gap ledger (config/ledger.yaml, docs/ledger.md)
- :mod:`liggghts_inputs.studies.fouling`    -- the fouling study (config/fouling.yaml, docs/fouling.md)
- :mod:`liggghts_inputs.studies.mechanisms` -- the fouling study's mechanism study (docs/fouling.md)
- :mod:`liggghts_inputs.studies.history`    -- the fouling study's beds with a history (docs/fouling.md)
"""
