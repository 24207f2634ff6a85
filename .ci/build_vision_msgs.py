"""Build vision_msgs (the five types kille uses) into a Python environment with ROS 2's wheels.

vision_msgs is not on PyPI. This builds it as colcon would, with rosidl's own generators from
the wheels (C structs, the C type support dispatcher, Fast DDS's and the introspection C type
supports, the Python classes) and gcc/g++, from the definitions kille registers (``kille.net.wire.VISION_MSGS``, the
vision_msgs 4.x ``.msg`` files without comments), and installs it into the running interpreter's
prefix: libraries into ``<prefix>/lib`` (where the wheels' bootstrapper puts LD_LIBRARY_PATH),
the package into site-packages, type descriptions into ``<prefix>/share/vision_msgs``.

    .venv-ros2/bin/python .ci/build_vision_msgs.py
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig
import tempfile
from pathlib import Path

PACKAGE = "vision_msgs"
DEPENDENCIES = ("std_msgs", "geometry_msgs", "builtin_interfaces")
PARTS = ("c", "ts_c", "fastrtps_c", "introspection_c")
RUNTIME_INCLUDES = (
    "rosidl_runtime_c",
    "rosidl_runtime_cpp",
    "rosidl_typesupport_interface",
    "rosidl_typesupport_c",
    "rosidl_typesupport_fastrtps_c",
    "rosidl_typesupport_fastrtps_cpp",
    "rosidl_typesupport_introspection_c",
    "rosidl_dynamic_typesupport",
    "rcutils",
    "rmw",
    "fastcdr",
)


def main() -> None:
    prefix = Path(sys.prefix)
    os.environ.setdefault("AMENT_PREFIX_PATH", str(prefix))
    with tempfile.TemporaryDirectory() as scratch:
        work = Path(scratch)
        names = write_idl(work)
        generated = generate(work, names, prefix)
        libraries = compile_libraries(generated, prefix)
        install(generated, libraries, prefix)
    print(f"{PACKAGE} built into {prefix}")


def write_idl(work: Path) -> list[str]:
    """kille's definitions as .msg files, translated to .idl by rosidl_adapter."""
    from rosidl_adapter.msg import convert_msg_to_idl

    from kille.net.wire import VISION_MSGS

    package = work / "msg_package"
    (package / "msg").mkdir(parents=True)
    names = []
    for msgtype, definition in VISION_MSGS.items():
        name = msgtype.rsplit("/", 1)[1]
        (package / "msg" / f"{name}.msg").write_text(definition, encoding="utf-8")
        convert_msg_to_idl(package, PACKAGE, Path("msg") / f"{name}.msg", work / "idl" / "msg")
        names.append(name)
    return names


def generate(work: Path, names: list[str], prefix: Path) -> Path:
    """Run rosidl's generators; returns the folder holding one subfolder per generator."""
    from rosidl_generator_c.cli import GenerateC
    from rosidl_generator_py.cli import GeneratePython
    from rosidl_typesupport_c.cli import GenerateCTypesupport
    from rosidl_typesupport_fastrtps_c.cli import GenerateFastRTPSCTypesupport
    from rosidl_typesupport_introspection_c.cli import GenerateIntrospectionCTypesupport

    files = [f"{work / 'idl'}:msg/{name}.idl" for name in names]
    includes = [str(prefix / "share")]
    out = work / "generated"
    GenerateC("c").generate(PACKAGE, files, includes, out / "c" / PACKAGE)
    GenerateCTypesupport("c").generate(PACKAGE, files, includes, out / "ts_c" / PACKAGE)
    GenerateFastRTPSCTypesupport("fastrtps_c").generate(
        PACKAGE, files, includes, out / "fastrtps_c" / PACKAGE
    )
    GenerateIntrospectionCTypesupport("introspection_c").generate(
        PACKAGE, files, includes, out / "introspection_c" / PACKAGE
    )
    python = GeneratePython("py", typesupport_implementations=["rosidl_typesupport_c"])
    python.generate(PACKAGE, files, includes, out / "py" / PACKAGE)
    return out


def compile_libraries(generated: Path, prefix: Path) -> dict[str, Path]:
    """The package's shared libraries, built with gcc/g++; by file name."""
    include = prefix / "include"
    flags = [f"-I{include / name}" for name in (*DEPENDENCIES, *RUNTIME_INCLUDES)]
    flags += [f"-I{include}", *(f"-I{generated / part}" for part in PARTS)]
    python_flags = [f"-I{sysconfig.get_paths()['include']}", f"-I{numpy_include()}"]
    lib = f"-L{prefix / 'lib'}"
    built = generated / "lib"
    built.mkdir()
    out = f"-L{built}"
    c_files = sorted((generated / "c" / PACKAGE / "msg" / "detail").glob("*.c"))
    fastrtps = sorted((generated / "fastrtps_c" / PACKAGE / "msg" / "detail").glob("*.cpp"))
    introspection = sorted(
        (generated / "introspection_c" / PACKAGE / "msg" / "detail").glob("*.c")
    )
    typesupport = sorted((generated / "ts_c" / PACKAGE / "msg").glob("*.cpp"))
    py_msg = sorted((generated / "py" / PACKAGE / "msg").glob("*_s.c"))
    py_ext = sorted((generated / "py" / PACKAGE).glob("*rosidl_typesupport_c.c"))
    dependency_libs = lambda kind: [f"-l{dep}__{kind}" for dep in DEPENDENCIES]  # noqa: E731
    targets = [
        (
            f"lib{PACKAGE}__rosidl_generator_c.so",
            "gcc",
            c_files,
            [*dependency_libs("rosidl_generator_c"), "-lrosidl_runtime_c", "-lrcutils"],
            [],
        ),
        (
            f"lib{PACKAGE}__rosidl_typesupport_fastrtps_c.so",
            "g++",
            fastrtps,
            [
                f"-l{PACKAGE}__rosidl_generator_c",
                *dependency_libs("rosidl_typesupport_fastrtps_c"),
                *dependency_libs("rosidl_generator_c"),
                "-lrosidl_typesupport_fastrtps_c",
                "-lrosidl_typesupport_fastrtps_cpp",
                "-lfastcdr",
                "-lrmw",
                "-lrosidl_runtime_c",
                "-lrcutils",
            ],
            ["-std=c++17"],
        ),
        (
            f"lib{PACKAGE}__rosidl_typesupport_introspection_c.so",
            "gcc",
            introspection,
            [
                f"-l{PACKAGE}__rosidl_generator_c",
                *dependency_libs("rosidl_typesupport_introspection_c"),
                *dependency_libs("rosidl_generator_c"),
                "-lrosidl_runtime_c",
                "-lrcutils",
            ],
            [],
        ),
        (
            f"lib{PACKAGE}__rosidl_typesupport_c.so",
            "g++",
            typesupport,
            [f"-l{PACKAGE}__rosidl_generator_c", "-lrosidl_typesupport_c", "-lrcutils"],
            ["-std=c++17"],
        ),
        (
            f"lib{PACKAGE}__rosidl_generator_py.so",
            "gcc",
            py_msg,
            [
                f"-l{PACKAGE}__rosidl_generator_c",
                f"-l{PACKAGE}__rosidl_typesupport_c",
                *dependency_libs("rosidl_generator_py"),
                *dependency_libs("rosidl_generator_c"),
                "-lrosidl_runtime_c",
                "-lrcutils",
            ],
            python_flags,
        ),
        (
            f"{PACKAGE}_s__rosidl_typesupport_c.so",
            "gcc",
            py_ext,
            [
                f"-l{PACKAGE}__rosidl_generator_py",
                f"-l{PACKAGE}__rosidl_typesupport_c",
                f"-l{PACKAGE}__rosidl_generator_c",
                "-lrosidl_runtime_c",
                "-lrcutils",
            ],
            python_flags,
        ),
    ]
    libraries = {}
    for name, compiler, sources, libs, extra in targets:
        target = built / name
        command = [compiler, "-shared", "-fPIC", "-O2", *extra, *flags, "-o", str(target)]
        command += [str(source) for source in sources]
        command += [out, lib, *libs, f"-Wl,-rpath,{prefix / 'lib'}"]
        subprocess.run(command, check=True)
        libraries[name] = target
    return libraries


def numpy_include() -> str:
    import numpy

    return numpy.get_include()


def install(generated: Path, libraries: dict[str, Path], prefix: Path) -> None:
    """Copy the package where the wheels' packages are."""
    site = Path(sysconfig.get_paths()["purelib"]) / PACKAGE
    shutil.rmtree(site, ignore_errors=True)
    shutil.copytree(generated / "py" / PACKAGE, site, ignore=shutil.ignore_patterns("*.c"))
    (site / "__init__.py").touch()
    for name, path in libraries.items():
        destination = site if name.startswith(f"{PACKAGE}_s__") else prefix / "lib"
        shutil.copy2(path, destination / name)
    share = prefix / "share" / PACKAGE / "msg"
    share.mkdir(parents=True, exist_ok=True)
    for description in (generated / "c" / PACKAGE / "msg").glob("*.json"):
        shutil.copy2(description, share / description.name)
    index = prefix / "share" / "ament_index" / "resource_index"
    for resource in ("packages", "rosidl_interfaces"):
        (index / resource).mkdir(parents=True, exist_ok=True)
        (index / resource / PACKAGE).write_text("", encoding="utf-8")


if __name__ == "__main__":
    main()
