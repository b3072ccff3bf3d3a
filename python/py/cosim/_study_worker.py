"""A worker process of a study: ``python -m cosim._study_worker STUDY [TIMEOUT]``, started by a
study's pool of workers, serves the cases it is sent until the pool ends."""

import sys

from cosim import _native

if __name__ == "__main__":
    timeout = float(sys.argv[2]) if len(sys.argv) > 2 and sys.argv[2] else None
    _native.NativeStudy.load(sys.argv[1]).serve(timeout)
