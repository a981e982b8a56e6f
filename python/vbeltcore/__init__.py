"""vbeltcore — temperature field and service life of V-belts in multi-pulley drives."""
from ._core import __version__  # noqa: F401
