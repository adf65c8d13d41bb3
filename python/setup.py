"""The wheel's platform tag. The metadata is pyproject.toml's; this file only says that a wheel holding the bundled
binaries (auv_fmu_gym/_bundled and the native extension auv_fmu_native, copied in by `make wheel`) is a Linux x86-64
wheel: the FMU, auv-policy-run and the extension are linked by zig against glibc 2.17, and the extension uses
CPython's stable ABI from 3.11 (PyO3's abi3-py311), hence cp311-abi3-manylinux_2_17_x86_64 (any CPython from 3.11).
A build without the bundle (an editable install in a checkout) stays py3-none-any."""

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
        return "cp311", "abi3", f"manylinux_{GLIBC_BASELINE}_x86_64"


bundled = (Path(__file__).resolve().parent / "auv_fmu_gym" / "_bundled").is_dir()
setup(**({"distclass": WithBinaries, "cmdclass": {"bdist_wheel": PlatformWheel}} if bundled else {}))
