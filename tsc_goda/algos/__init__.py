"""Offline learners, one file each: bc, bcq (discrete BCQ), cql (discrete CQL), datalight (DataLight-style)."""

from tsc_goda.algos.bc import BC
from tsc_goda.algos.bcq import BCQ
from tsc_goda.algos.cql import CQL
from tsc_goda.algos.datalight import DataLight

ALGOS = {c.name: c for c in (BC, BCQ, CQL, DataLight)}

__all__ = ["ALGOS", "BC", "BCQ", "CQL", "DataLight"]
