"""PNG plots with gnuplot."""
import shutil
import subprocess


def gnuplot(script, out_png, size=(900, 600), errors=None):
    """Render a gnuplot script to out_png (pngcairo, size in pixels); returns
    True on success, False if gnuplot is missing or fails (its stderr is
    appended to the list errors when given)."""
    if shutil.which("gnuplot") is None:
        if errors is not None:
            errors.append("gnuplot not installed")
        return False
    full = 'set terminal pngcairo size %d,%d font ",11"\nset output "%s"\n%s\n' % (size[0], size[1], out_png, script)
    p = subprocess.run(["gnuplot"], input=full, capture_output=True, text=True)
    if p.returncode != 0 and errors is not None:
        errors.append(p.stderr)
    return p.returncode == 0
