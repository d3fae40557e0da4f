"""Checks shared by the plot tests (test_plot_*.py): a drawn figure is a PNG with two panels side
by side that is not blank; a refused input is exit 2 with one line on stderr, no traceback and no
file written. Each appends what it finds wrong to `failures`."""
import os

import matplotlib.image


def check_png(png, failures):
    if not os.path.exists(png):
        failures.append(f"{png} not written")
        return
    with open(png, "rb") as f:
        if f.read(8) != b"\x89PNG\r\n\x1a\n":
            failures.append(f"{png} is not a PNG")
            return
    image = matplotlib.image.imread(png)
    if image.shape[0] < 400 or image.shape[1] < 1.5 * image.shape[0]:
        failures.append(f"{png}: {image.shape[1]}x{image.shape[0]} pixels, expected two panels side by side")
    elif image[..., :3].std() < 0.05:
        failures.append(f"{png} looks blank")


def check_refused(r, what, expected, out, failures):
    """Exit 2, one line on stderr that says `expected`, no traceback, nothing written."""
    lines = r.stderr.strip().splitlines()
    if r.returncode != 2 or len(lines) != 1 or expected not in r.stderr or "Traceback" in r.stderr:
        failures.append(f"{what}: exit {r.returncode}, stderr {r.stderr!r} (expected exit 2 and one line with {expected!r})")
    if os.path.exists(out):
        failures.append(f"{what}: {out} written")
