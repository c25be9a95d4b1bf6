"""The example home's simulated sensors.

``thermal_model`` (the rooms' heat and moisture over time, plain logic), ``home_model`` (the
model's picture of a home, read from a bundle, plain logic), ``sensors`` (the simulated sensors
that the model drives at run time) and ``backfill`` (their first week of history).
"""
