"""ctest install.python: the relsph_exact module installed by `cmake --install` imports from the
prefix's site-packages (given as argv[1]) and solves the relativistic Sod problem (p* to 1e-9,
SPEC.md §5)."""
import sys
from pathlib import Path

site = Path(sys.argv[1]).resolve()
sys.path.insert(0, str(site))
import relsph_exact  # noqa: E402

module = Path(relsph_exact.__file__).resolve()
if module.parent != site:
    sys.exit(f"relsph_exact imported from {module}, not from {site}")
p = relsph_exact.riemann_star((1.0, 1.0, 0.0), (0.125, 0.1, 0.0), 5.0 / 3.0)["p_star"]
if not abs(p / 0.3089099552 - 1.0) < 1e-9:
    sys.exit(f"p* = {p!r}, expected 0.3089099552")
print(f"relsph_exact {relsph_exact.__version__} from {module}: Sod p* = {p:.10f}")
