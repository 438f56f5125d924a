# The Python package: graspkit/ (pure Python) beside the native module _graspkit, assembled in <build>/python so
# that PYTHONPATH=<build>/python finds it, and installed into lib/python3/dist-packages (Debian's path).
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(_graspkit graspkit_module.cpp)
set(GRASPKIT_PYTHON ${PYTHON_EXECUTABLE} PARENT_SCOPE)  # the tests run the package with the interpreter it was built for
target_link_libraries(_graspkit PRIVATE graspkit_app)
target_compile_options(_graspkit PRIVATE ${GRASPKIT_WARNINGS})
set_target_properties(_graspkit PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/graspkit)

set(GRASPKIT_PYTHON_FILES __init__.py __init__.pyi dask.py py.typed)
foreach(file ${GRASPKIT_PYTHON_FILES})
  configure_file(graspkit/${file} ${PROJECT_BINARY_DIR}/python/graspkit/${file} COPYONLY)
endforeach()

set(GRASPKIT_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/graspkit)
install(TARGETS _graspkit LIBRARY DESTINATION ${GRASPKIT_PYTHON_INSTALL_DIR})
list(TRANSFORM GRASPKIT_PYTHON_FILES PREPEND graspkit/)
install(FILES ${GRASPKIT_PYTHON_FILES} DESTINATION ${GRASPKIT_PYTHON_INSTALL_DIR})
