"""The package's command-line tools (each runs as ``.venv/bin/python tools/<name>.py``).

- :mod:`tools.config_table` -- config/README.md written from config/schema.yaml
- :mod:`tools.digest`       -- a digest of every result, to show a change moved none
- :mod:`tools.kernel`       -- the deposition kernel at a diameter and speed, or over a flow
- :mod:`tools.rerun`        -- a run again from its run record
- :mod:`tools.run`          -- a workflow run with its progress and the time it has left
"""
