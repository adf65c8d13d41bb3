"""The wheel's platform tag. The metadata is pyproject.toml's; this file only says that a wheel holding the bundled
binaries (auv_fmu_gym/_bundled, copied in by `make wheel`) is a Linux x86-64 wheel for any Python 3: the FMU and
auv-policy-run are linked by zig against glibc 2.17 and use no Python ABI, hence py3-none-manylinux_2_17_x86_64. A
build without the bundle (an editable install in a checkout) stays py3-none-any."""

from pathlib import Path

from setuptools import setup
from setuptools.command.bdist_wheel import bdist_wheel
from setuptools.dist import Distribution

GLIBC_BASELINE = "2_17"


class WithBinaries(Distribution):
    """Binaries belong in platlib (auditwheel refuses ELF files under purelib): a distribution that says it has
    native parts is built into the platform's library folder, the wheel's root."""

    def has_ext_modules(self):
        return True


class PlatformWheel(bdist_wheel):
    def get_tag(self):
        return "py3", "none", f"manylinux_{GLIBC_BASELINE}_x86_64"


bundled = (Path(__file__).resolve().parent / "auv_fmu_gym" / "_bundled").is_dir()
setup(**({"distclass": WithBinaries, "cmdclass": {"bdist_wheel": PlatformWheel}} if bundled else {}))
