"""Batch comparison of planners: scenario trials and tournaments, run on a local process
pool or Ray, into a results file, a summary and figures (``mirosot compare``,
``mirosot tournament``)."""
