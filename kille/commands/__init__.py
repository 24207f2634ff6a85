"""The command groups of the ``kille`` command line."""
