"""Plots of a studyrun results database, one module per plot kind.

common.py holds what every plot needs (the database, its registries, labels,
saving); each kind module has one entry point plot(con, args); cli.py parses
the command line of scripts/plot. A new kind is a new module plus one line in
cli.KINDS.
"""
