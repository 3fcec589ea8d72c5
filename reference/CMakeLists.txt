add_library(granref_lib
  src/engine/engine.cpp
  src/engine/reference_engine.cpp
  src/engine/cell_list_engine.cpp
  src/integrate/velocity_verlet.cpp
  src/integrate/integrator.cpp
  src/integrate/odeint_integrators.cpp
  src/observe/ledger.cpp
  src/observe/slip_detector.cpp
  src/observe/rattlers.cpp
  src/observe/cages.cpp
  src/io/resources.cpp
  src/io/lammps_data.cpp
  src/validate/cases.cpp
  src/validate/case_cooling.cpp
  src/validate/case_stick_slip.cpp
  src/validate/codes.cpp
  src/observe/log_bins.cpp
  src/scene/plate.cpp
  src/scene/stick_slip.cpp
  src/scene/binary_collision.cpp
  src/scene/cooling.cpp
  src/scene/tile.cpp
  src/scene/scene.cpp
  src/scene/toy_cage.cpp
  src/protocol/prepare.cpp
  src/protocol/collision.cpp
  src/io/case_file.cpp
  src/io/output.cpp
  src/io/checkpoint.cpp
  src/io/tsv_reader.cpp
  src/io/lammps_export.cpp
  src/protocol/drive.cpp
  src/validate/forces.cpp
  src/observe/metadata.cpp
  src/protocol/replica.cpp
  src/protocol/campaign.cpp
  src/protocol/state.cpp
  src/analysis/fits.cpp
  src/analysis/collapse.cpp
  src/analysis/running_exponent.cpp
  src/analysis/campaign_analysis.cpp
  src/protocol/toy.cpp
  src/validate/tools.cpp
  src/validate/lammps_state.cpp
)
target_include_directories(granref_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(granref_lib PUBLIC GRANREF_VERSION="${PROJECT_VERSION}")
# -ffp-contract=off: see the top-level CMakeLists.txt (floating-point policy).
target_compile_options(granref_lib PRIVATE -ffp-contract=off -Wall -Wextra)
# The cell list's frictional force loop is vectorised (engine/cell_list_engine.cpp
# friction_force_loop). Two flags let the compiler do it and change no value:
# -fno-math-errno (sqrt need not set errno, so it is the sqrt instruction,
# correctly rounded either way) and -fno-trapping-math (an operation whose
# result is discarded, e.g. the Coulomb law's limit/F of a sticking contact,
# may be computed: only floating-point exception flags could differ, and
# granref reads none). Every result stays bitwise that of the branchy scalar
# loop (tests/unit/test_threads.cpp, the committed campaign re-runs).
set_source_files_properties(src/engine/cell_list_engine.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
target_link_libraries(granref_lib PUBLIC Eigen3::Eigen Boost::headers GSL::gsl
  tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
# OpenMP: the cell-list engine's threaded force path (EngineConfig::threads).
target_link_libraries(granref_lib PRIVATE OpenMP::OpenMP_CXX)

add_executable(granref app/main.cpp app/commands.cpp)
target_compile_options(granref PRIVATE -Wall -Wextra)
target_link_libraries(granref PRIVATE granref_lib CLI11::CLI11)
# The analyze command finds its plotting script beside the sources.
target_compile_definitions(granref PRIVATE GRANREF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# cmake --install: the program, and the plotting scripts it calls, which it
# finds relative to itself (io/resources.hpp).
include(GNUInstallDirs)
install(TARGETS granref RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/validation/plots/plot_campaign.py ${PROJECT_SOURCE_DIR}/validation/plots/plot_toy.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/granref/plots)
