"""hoikit from Python: camera models, calibration files, triangulation, marker poses,
synchronisation, ranging, benchmark metrics and the hand model on numpy arrays.

    PYTHONPATH=build/python /usr/bin/python3 -c 'import hoikit'

See docs/python.md. Units are SI (metres, radians, seconds); pixels follow OpenCV.
"""
from . import errors
from ._hoikit import *  # noqa: F401,F403
from .errors import BadInputError, Error, InternalError, IoError, UsageError  # noqa: F401

__version__ = "0.1.0"
