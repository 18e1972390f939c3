# The forage Python package, built into ${PROJECT_BINARY_DIR}/python/forage: the compiled
# _forage extension beside the pure-Python modules, so that PYTHONPATH=build/python imports it
# from a source tree. `cmake --install` puts the package into the interpreter's site-packages
# (FORAGE_PYTHON_INSTALL_DIR, by default its platlib).

set(FORAGE_PYTHON_PACKAGE ${PROJECT_BINARY_DIR}/python/forage)
file(GLOB FORAGE_PYTHON_BINDINGS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO of the bindings (a minute of serial linking on a small machine for nothing:
# the library they call is not LTO-built).
pybind11_add_module(_forage MODULE NO_EXTRAS ${FORAGE_PYTHON_BINDINGS})
target_link_libraries(_forage PRIVATE forage_io forage_warnings)
# pybind11's own headers do not pass -Wshadow -Wconversion; ours still do.
target_compile_options(_forage PRIVATE -Wno-shadow -Wno-conversion)
set_target_properties(_forage PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FORAGE_PYTHON_PACKAGE})

file(GLOB FORAGE_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/forage/*.py)
foreach(source IN LISTS FORAGE_PYTHON_SOURCES)
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${FORAGE_PYTHON_PACKAGE}/${name} COPYONLY)
endforeach()

execute_process(COMMAND ${PYTHON_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE FORAGE_PYTHON_PLATLIB OUTPUT_STRIP_TRAILING_WHITESPACE)
set(FORAGE_PYTHON_INSTALL_DIR ${FORAGE_PYTHON_PLATLIB} CACHE PATH
    "Where cmake --install puts the forage Python package (default: the interpreter's site-packages)")
install(TARGETS _forage LIBRARY DESTINATION ${FORAGE_PYTHON_INSTALL_DIR}/forage)
install(FILES ${FORAGE_PYTHON_SOURCES} DESTINATION ${FORAGE_PYTHON_INSTALL_DIR}/forage)

if(FORAGE_BUILD_TESTS)
  # One ctest per pytest file, so that ctest -j runs them side by side; the examples run as
  # tests too, headless, on few seeds.
  set(FORAGE_PYTHON_ENV "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "MPLBACKEND=Agg"
                        "FORAGE_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "PYTHONDONTWRITEBYTECODE=1")
  if(TARGET forage)
    list(APPEND FORAGE_PYTHON_ENV "FORAGE_BINARY=$<TARGET_FILE:forage>")
  endif()
  file(GLOB FORAGE_PYTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test IN LISTS FORAGE_PYTESTS)
    get_filename_component(name ${test} NAME_WE)
    add_test(NAME python.${name} COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
             WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${FORAGE_PYTHON_ENV}")
  endforeach()
  set(FORAGE_EXAMPLES ${PROJECT_SOURCE_DIR}/examples/python)
  add_test(NAME python.example.compare_planners
           COMMAND ${PYTHON_EXECUTABLE} ${FORAGE_EXAMPLES}/compare_planners.py --seeds 1-2
                   --out ${PROJECT_BINARY_DIR}/examples/compare_planners
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME python.example.my_planner
           COMMAND ${PYTHON_EXECUTABLE} ${FORAGE_EXAMPLES}/my_planner.py --seeds 1-2
                   --out ${PROJECT_BINARY_DIR}/examples/my_planner
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.example.compare_planners python.example.my_planner
                       PROPERTIES ENVIRONMENT "${FORAGE_PYTHON_ENV}")
endif()
