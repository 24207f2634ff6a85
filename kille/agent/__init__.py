"""The wiring: backend → perception → facts → engine → actions → perception.

The agent, its actions, the grounder, the scenario runner and the console session.
"""
