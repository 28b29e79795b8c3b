"""The key of the package's sources, taken as the package is imported, before any of its other modules.

`cafaxc.engines.compiled` names its numba-cached entries by it. Taken later (the compiled module is imported at the
first simulation), a file edited in between would be hashed as it is now while the modules run it as it was when
imported, and the code compiled from those modules cached under the new key.
"""
import hashlib
from pathlib import Path


def source_key(root):
    """12 hex digits of a SHA-1 over every ``*.py`` file under ``root``: its path (relative to ``root``), its size
    and its bytes, so an edit, a rename or code moved from one file to another all give a new key."""
    digest = hashlib.sha1()
    for path in sorted(root.rglob("*.py")):
        data = path.read_bytes()
        digest.update(f"{path.relative_to(root).as_posix()}\0{len(data)}\0".encode())
        digest.update(data)
    return digest.hexdigest()[:12]


ROOT = Path(__file__).resolve().parent
SOURCE_KEY = source_key(ROOT)
