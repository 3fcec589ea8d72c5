# The library as one target per layer (docs/design.md "Layers"), each seeing
# the headers of itself and of the layers it depends on, and no others: a
# layer's include tree (build/layers/<layer>/granref/) holds links to just
# those folders of include/granref/, so an include that climbs to a higher
# layer fails to compile. Every header is also compiled on its own in its
# layer's tree (granref_headers_<layer>), so a header-only layer (core,
# contact) is held to its layers too, and every header includes what it uses.
#
#   core       params, particles, box, system state, contact model (data), histories, RNG, errors
#   contact    the contact law: one evaluator per sub-model, their composition, the dispatch
#   engine     the reference and cell-list engines
#   integrate  the integrators and the instability guard
#   scene      scene builders (stick-slip, collision, cooling gas, toy cage, plates, tiles)
#   observe    ledger, slip detector, rattlers, cages, log bins, derived metadata
#   io         case files, checkpoints, outputs, LAMMPS data and decks, tables
#   analysis   fits, the running exponent, collapses, a campaign's analysis
#   protocol   the loops that move a state: preparation, driven run, replica, campaign, toy
#   validate   granref validate and the cross-code tools (forces, bench, tile, import)
set(granref_layers core contact engine integrate scene observe io analysis protocol validate)
set(granref_deps_core "")
set(granref_deps_contact core)
set(granref_deps_engine contact)
set(granref_deps_integrate engine)
set(granref_deps_scene contact)
set(granref_deps_observe contact)
set(granref_deps_io core)
set(granref_deps_analysis io)
set(granref_deps_protocol analysis io observe scene integrate)
set(granref_deps_validate protocol)

# Each layer's closure: itself and everything it depends on, transitively.
foreach(layer IN LISTS granref_layers)
  set(closure ${layer})
  set(todo ${granref_deps_${layer}})
  while(todo)
    list(POP_FRONT todo dep)
    if(NOT dep IN_LIST closure)
      list(APPEND closure ${dep})
      list(APPEND todo ${granref_deps_${dep}})
    endif()
  endwhile()
  set(granref_closure_${layer} ${closure})
  set(tree ${CMAKE_CURRENT_BINARY_DIR}/layers/${layer})
  file(REMOVE_RECURSE ${tree})
  file(MAKE_DIRECTORY ${tree}/granref)
  foreach(visible IN LISTS closure)
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/include/granref/${visible} ${tree}/granref/${visible} SYMBOLIC)
  endforeach()
endforeach()

# Third-party libraries, by the layer that uses them (and what links it).
set(granref_libs_core Threads::Threads)
set(granref_libs_engine OpenMP::OpenMP_CXX)
set(granref_libs_integrate Boost::headers)
set(granref_libs_observe nlohmann_json::nlohmann_json fmt::fmt)
set(granref_libs_io Boost::headers tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt)
set(granref_libs_analysis GSL::gsl nlohmann_json::nlohmann_json fmt::fmt)
set(granref_libs_protocol nlohmann_json::nlohmann_json fmt::fmt)
set(granref_libs_validate Boost::headers nlohmann_json::nlohmann_json fmt::fmt)
set(granref_libs_scene fmt::fmt)

foreach(layer IN LISTS granref_layers)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/*.cpp)
  if(sources)
    add_library(granref_${layer} STATIC ${sources})
    set(scope PUBLIC)
    # -ffp-contract=off: see the top-level CMakeLists.txt (floating-point policy).
    target_compile_options(granref_${layer} PRIVATE -ffp-contract=off -Wall -Wextra)
  else()
    add_library(granref_${layer} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(granref_${layer} ${scope} ${CMAKE_CURRENT_BINARY_DIR}/layers/${layer})
  foreach(dep IN LISTS granref_deps_${layer})
    target_link_libraries(granref_${layer} ${scope} granref_${dep})
  endforeach()
  if(granref_libs_${layer})
    target_link_libraries(granref_${layer} ${scope} ${granref_libs_${layer}})
  endif()
endforeach()
target_compile_definitions(granref_core INTERFACE GRANREF_VERSION="${PROJECT_VERSION}")
# The cell list's frictional force loop is vectorised (engine/cell_list_engine.cpp
# friction_force_loop). Two flags let the compiler do it and change no value:
# -fno-math-errno (sqrt need not set errno, so it is the sqrt instruction,
# correctly rounded either way) and -fno-trapping-math (an operation whose
# result is discarded, e.g. the Coulomb law's limit/F of a sticking contact,
# may be computed: only floating-point exception flags could differ, and
# granref reads none). Every result stays bitwise that of the branchy scalar
# loop (tests/unit/test_threads.cpp, the committed campaign re-runs).
set_source_files_properties(src/engine/cell_list_engine.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")

# Every header on its own, in its layer's tree.
option(GRANREF_CHECK_HEADERS "compile every library header on its own in its layer's include tree" ON)
if(GRANREF_CHECK_HEADERS)
  foreach(layer IN LISTS granref_layers)
    file(GLOB headers RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/include CONFIGURE_DEPENDS
         ${CMAKE_CURRENT_SOURCE_DIR}/include/granref/${layer}/*.hpp)
    set(tus "")
    foreach(h IN LISTS headers)
      string(MAKE_C_IDENTIFIER ${h} id)
      set(tu ${CMAKE_CURRENT_BINARY_DIR}/header-check/${id}.cpp)
      file(CONFIGURE OUTPUT ${tu} CONTENT "#include \"${h}\"\n")
      list(APPEND tus ${tu})
    endforeach()
    add_library(granref_headers_${layer} OBJECT ${tus})
    target_link_libraries(granref_headers_${layer} PRIVATE granref_${layer})
    target_compile_options(granref_headers_${layer} PRIVATE -Wall -Wextra)
  endforeach()
endif()

# The whole library, for the program, the tests and the studies.
add_library(granref_lib INTERFACE)
target_link_libraries(granref_lib INTERFACE granref_validate)

add_executable(granref app/main.cpp app/commands.cpp app/mpi_campaign.cpp)
target_compile_options(granref PRIVATE -Wall -Wextra)
target_link_libraries(granref PRIVATE granref_lib CLI11::CLI11)
# MPI campaigns (`mpirun granref campaign`, app/mpi_campaign.hpp): only the
# program links MPI, and only when it is found (Debian: libopenmpi-dev);
# without it the library and every other command are the same.
set(GRANREF_MPI AUTO CACHE STRING "MPI campaigns: AUTO (when found), ON (required), OFF")
set_property(CACHE GRANREF_MPI PROPERTY STRINGS AUTO ON OFF)
if(GRANREF_MPI STREQUAL "ON")
  find_package(MPI REQUIRED COMPONENTS CXX)
elseif(GRANREF_MPI STREQUAL "AUTO")
  find_package(MPI QUIET COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND AND NOT GRANREF_MPI STREQUAL "OFF")
  target_link_libraries(granref PRIVATE MPI::MPI_CXX)
  target_compile_definitions(granref PRIVATE GRANREF_HAVE_MPI=1)
  set(GRANREF_HAVE_MPI ON CACHE INTERNAL "the program is built with MPI")
  message(STATUS "granref: MPI campaigns on (MPI ${MPI_CXX_VERSION})")
else()
  set(GRANREF_HAVE_MPI OFF CACHE INTERNAL "the program is built with MPI")
  message(STATUS "granref: MPI campaigns off (GRANREF_MPI=${GRANREF_MPI}; MPI found: ${MPI_CXX_FOUND})")
endif()
# The analyze command finds its plotting script beside the sources.
target_compile_definitions(granref PRIVATE GRANREF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# cmake --install: the program, and the plotting scripts and adapters it
# calls, which it finds relative to itself (io/resources.hpp).
include(GNUInstallDirs)
install(TARGETS granref RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/validation/plots/plot_campaign.py ${PROJECT_SOURCE_DIR}/validation/plots/plot_toy.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/granref/plots)
install(FILES ${PROJECT_SOURCE_DIR}/validation/adapters/yade.py ${PROJECT_SOURCE_DIR}/validation/adapters/lammps.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/granref/adapters)
