"""A home's history.

``query`` and ``buckets`` (history requests, buckets and filters; plain logic), ``recorder``
(reading series from the recorder's statistics and states) and ``home_series`` (the entities of
one home's series, in the live values' form, and the share of a room above a value).
"""
