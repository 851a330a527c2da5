"""The study's published per-generation data (data/paper_2020/*_mean_median_best_0.pkl).

Each file is a Python 2 pickle of seven lists; the first three hold the population's mean,
median and best fitness per generation as numpy float64 scalars. They are read here without
numpy's own unpickling: only the two classes such a file names are accepted (stand-ins decode
the 8-byte little-endian doubles), anything else is refused, nothing is executed.
"""

import pickle
import struct
from pathlib import Path

import pandas as pd

from .errors import InputError


class _DType:
    """Stand-in for numpy.dtype: keeps the type code ("f8") and byte order."""

    def __init__(self, code, align=0, copy=1):
        self.code = code
        self.order = "<"

    def __setstate__(self, state):
        if isinstance(state, tuple) and len(state) > 1 and state[1] in ("<", ">", "|", "="):
            self.order = state[1]


def _scalar(dtype, data):
    """Stand-in for numpy.core.multiarray.scalar: a float64 from its 8 bytes."""
    if not isinstance(dtype, _DType) or dtype.code != "f8":
        raise pickle.UnpicklingError("only float64 scalars are supported")
    raw = data.encode("latin-1") if isinstance(data, str) else bytes(data)
    if len(raw) != 8:
        raise pickle.UnpicklingError(f"a float64 scalar needs 8 bytes, found {len(raw)}")
    return struct.unpack(">d" if dtype.order == ">" else "<d", raw)[0]


class _Unpickler(pickle.Unpickler):
    _allowed = {("numpy.core.multiarray", "scalar"): _scalar, ("numpy", "dtype"): _DType}

    def find_class(self, module, name):
        try:
            return self._allowed[(module, name)]
        except KeyError:
            raise pickle.UnpicklingError(f"class {module}.{name} is not allowed") from None


def read_mean_median_best(path):
    """The per-generation table of one of the study's runs: generation, mean, median, best."""
    path = Path(path)
    try:
        with path.open("rb") as f:
            lists = _Unpickler(f, encoding="latin-1").load()
    except OSError as e:
        raise InputError(path, "/", f"cannot read the file ({e.strerror})") from None
    except (pickle.UnpicklingError, EOFError, ValueError, TypeError, struct.error) as e:
        raise InputError(path, "/", f"expected the study's pickled mean/median/best lists ({e})") \
            from None
    if not isinstance(lists, list) or len(lists) < 3 or not all(
            isinstance(x, list) for x in lists[:3]):
        raise InputError(path, "/", "expected a list of at least three lists (mean, median, best)")
    mean, median, best = lists[:3]
    if not (len(mean) == len(median) == len(best)) or not mean:
        raise InputError(path, "/", "expected mean, median and best lists of one non-zero length")
    for k, values in enumerate((mean, median, best)):
        if not all(isinstance(v, float) for v in values):
            raise InputError(path, f"/{k}", "expected float64 values")
    return pd.DataFrame({"generation": range(len(mean)), "mean": mean, "median": median,
                         "best": best})
