"""kille: situated agents that learn grounded language through interaction."""

__version__ = "0.1.0"
