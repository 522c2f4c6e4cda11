"""Reads an mmc LCM event log in Python: every event with its channel, time and decoded message.

    import mmc_lcm_log
    for event in mmc_lcm_log.read("run.lcm"):
        if event.channel == "MMC_STATE":
            print(event.utime, len(event.message.cubes))

Needs the pinned lcm package (tools/python/requirements.txt, in .venv/ after tools/bootstrap.sh)
and the generated types on the path: PYTHONPATH=build/lcm_types/python:tools/python.
As a program (`mmc_lcm_log.py LOG.lcm`) it prints one JSON object per event.
"""

import inspect
import json
import sys
from typing import Iterator, NamedTuple, Optional

import lcm
import mmc


class Event(NamedTuple):
    channel: str
    utime: int                # when the logger received it, µs since the epoch
    type_name: Optional[str]  # None for a message of no mmc type
    message: object           # the decoded message, or None


def _types_by_fingerprint():
    return {cls._get_packed_fingerprint(): cls for _, cls in inspect.getmembers(mmc, inspect.isclass)}


def read(path) -> Iterator[Event]:
    """Every event of the log at `path`, in order; raises OSError for a file that is no log."""
    types = _types_by_fingerprint()
    for event in lcm.EventLog(str(path), "r"):
        cls = types.get(bytes(event.data[:8]))
        message = cls.decode(event.data) if cls else None
        yield Event(event.channel, event.timestamp, cls.__name__ if cls else None, message)


def to_plain(value):
    """A message as dicts and lists; byte fields as their length (camera frames are megabytes)."""
    if hasattr(value, "__slots__"):
        return {name: to_plain(getattr(value, name)) for name in value.__slots__}
    if isinstance(value, (bytes, bytearray)):
        return {"bytes": len(value)}
    if isinstance(value, (list, tuple)):
        return [to_plain(v) for v in value]
    return value


def main(argv) -> int:
    if len(argv) != 2:
        print("usage: mmc_lcm_log.py LOG.lcm", file=sys.stderr)
        return 2
    try:
        for e in read(argv[1]):
            print(json.dumps({"channel": e.channel, "utime": e.utime, "type": e.type_name,
                              "message": to_plain(e.message)}))
    except (OSError, ValueError) as error:
        print(f"error: {argv[1]}: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
