"""Evaluation protocols of the papers, run on the whole agent with a simulated tutor."""
