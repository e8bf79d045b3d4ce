# SPDX-License-Identifier: MIT
# The Python module `b720` (issue 25): the package b720/ (pure Python over the extension _b720),
# assembled in build/python/b720/ so that a .pth naming build/python (tools/quickstart.sh writes
# it) or PYTHONPATH imports it. Above every floor: it links the cli floor (trim/linearize JSON)
# and through it the rest, as the b720 command does.
# Debian's interpreter, the one the generator runs under (other python3 on PATH lack numpy).
set(PYTHON_EXECUTABLE ${B720_PYTHON} CACHE FILEPATH "Python the module is built for")
find_package(pybind11 CONFIG REQUIRED)  # Debian pybind11-dev
# Where `cmake --install` and the Debian package put the package: Debian's dist-packages.
set(B720_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "Install folder of the b720 Python package")
# NO_EXTRAS: no LTO (the floors are not LTO objects; the link stays seconds) and no strip.
pybind11_add_module(_b720 MODULE NO_EXTRAS src/module.cc src/simulation.cc)
target_link_libraries(_b720 PRIVATE b720_cli)
set(B720_PY_DIR ${PROJECT_BINARY_DIR}/python/b720)
set_target_properties(_b720 PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${B720_PY_DIR})
# The pure-Python files are copied on every change (configure_file tracks them).
foreach(f __init__.py __init__.pyi _errors.py py.typed)
  configure_file(b720/${f} ${B720_PY_DIR}/${f} COPYONLY)
endforeach()
install(TARGETS _b720 LIBRARY DESTINATION ${B720_PYTHON_INSTALL_DIR}/b720 COMPONENT python)
install(FILES b720/__init__.py b720/__init__.pyi b720/_errors.py b720/py.typed DESTINATION ${B720_PYTHON_INSTALL_DIR}/b720 COMPONENT python)
