# The Python module vkbtf._vkbtf (pybind11) over the same engine library the CLI links, built by
# `pip install .` (pyproject.toml: VKBTF_PYTHON=ON builds only the engine and this module, or links
# an installed engine, VKBTF_ENGINE_PREFIX).
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(_vkbtf MODULE
  src/module.cpp
  src/arrays.cpp
  src/material.cpp
  src/commands.cpp)
target_compile_options(_vkbtf PRIVATE ${VKBTF_WARNINGS})
target_link_libraries(_vkbtf PRIVATE vkbtf::engine)
install(TARGETS _vkbtf LIBRARY DESTINATION vkbtf)
