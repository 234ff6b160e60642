"""Identification (the paper's Sec. IV): preflight fit to the database, Cramér-Rao selection,
and the postflight update of the identifiable parameters from flight data.

It reads what a flight test gives — flight data, the vehicle description, the database, the
model — and never :mod:`aerosim.world`.
"""
