from ._hoikit import *  # noqa: F401,F403
from .errors import BadInputError as BadInputError, Error as Error
from .errors import InternalError as InternalError, IoError as IoError
from .errors import UsageError as UsageError

__version__: str
