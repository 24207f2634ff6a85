"""Incremental parsing of the tutor's language into dialogue acts."""
