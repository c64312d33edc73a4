"""The physics: what a contact is, before any bed or run.

- :mod:`liggghts_inputs.physics.materials` -- materials, contact pairs and their checks
- :mod:`liggghts_inputs.physics.theory`    -- Hertz theory, the thesis law (eqs 4.4-4.20), Thornton & Ning
- :mod:`liggghts_inputs.physics.laws`      -- the contact-law registry: each law named once
"""
