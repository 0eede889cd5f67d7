# One static library per module, each linking only what it uses; PUBLIC where
# its headers expose a dependency, PRIVATE otherwise. The layering itself
# (which module may include which, and which third-party headers) is checked
# on every build by cmake/CheckLayers.cmake: a stray include fails the build.
set(generated ${PROJECT_BINARY_DIR}/generated)

add_custom_target(studyrun_check_layers
  COMMAND ${CMAKE_COMMAND} -DENGINE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake
  COMMENT "Checking the engine's include layers" VERBATIM)

# The git revision is provenance: read at build time, not configure time.
add_custom_target(studyrun_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${generated}/git_revision.cc
          -P ${PROJECT_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${generated}/git_revision.cc VERBATIM)

configure_file(common/version.cc.in ${generated}/version.cc @ONLY)
# schemas/migrations/NNN-name.sql, one file per schema step, are the single
# source of the database schema: embed them in order (step N is file N, no
# gaps). Their count is the schema version; a new file re-runs this at build.
file(GLOB STUDYRUN_SCHEMA_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/schemas/migrations/*.sql)
list(SORT STUDYRUN_SCHEMA_FILES)
set(STUDYRUN_SCHEMA_STEPS "")
set(STUDYRUN_SCHEMA_VERSION 0)
foreach(step_file IN LISTS STUDYRUN_SCHEMA_FILES)
  get_filename_component(step_name ${step_file} NAME)
  math(EXPR STUDYRUN_SCHEMA_VERSION "${STUDYRUN_SCHEMA_VERSION} + 1")
  math(EXPR step_number "${STUDYRUN_SCHEMA_VERSION} + 1000")  # 1000 + N: N with leading zeros
  string(SUBSTRING ${step_number} 1 3 step_number)
  if(NOT step_name MATCHES "^${step_number}-[a-z0-9-]+\\.sql$")
    message(FATAL_ERROR "schemas/migrations/${step_name}: schema step ${STUDYRUN_SCHEMA_VERSION} must be named "
                        "${step_number}-<name>.sql (lower case, digits, '-'), the steps numbered 001, 002, ... without gaps")
  endif()
  file(READ ${step_file} step_sql)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${step_file})
  if(step_sql MATCHES "\\)STUDYRUN_SQL")
    message(FATAL_ERROR "schemas/migrations/${step_name} holds ')STUDYRUN_SQL', the delimiter of its embedding")
  endif()
  string(APPEND STUDYRUN_SCHEMA_STEPS "    {\"${step_name}\", R\"STUDYRUN_SQL(${step_sql})STUDYRUN_SQL\"},\n")
endforeach()
if(STUDYRUN_SCHEMA_VERSION EQUAL 0)
  message(FATAL_ERROR "schemas/migrations holds no schema step")
endif()
configure_file(store/schema_sql.cc.in ${generated}/schema_sql.cc @ONLY)

set(STUDYRUN_MODULES)
function(studyrun_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(studyrun_${name} STATIC ${M_SOURCES})
  add_library(studyrun::${name} ALIAS studyrun_${name})
  target_include_directories(studyrun_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/studyrun>)
  target_link_libraries(studyrun_${name} PUBLIC ${M_PUBLIC} PRIVATE ${M_PRIVATE})
  target_compile_features(studyrun_${name} PUBLIC cxx_std_17)
  set_target_properties(studyrun_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  add_dependencies(studyrun_${name} studyrun_check_layers)
  set(STUDYRUN_MODULES ${STUDYRUN_MODULES} studyrun_${name} PARENT_SCOPE)
endfunction()

studyrun_module(common
  SOURCES common/sha256.cc ${generated}/version.cc ${generated}/git_revision.cc)
add_dependencies(studyrun_common studyrun_git_revision)
studyrun_module(model
  SOURCES model/band_matrix.cc model/bearing_coefficients.cc model/pchip.cc model/disk_geometry.cc model/fe_eigen.cc model/two_plane.cc model/fe_rotor.cc model/fe_soft_support.cc model/modal_rotor.cc model/directional_system.cc model/model.cc model/shaft_element.cc model/stator_description.cc model/whirl_modes.cc model/paper_models.cc model/parameter_value.cc model/parameters.cc
          model/parameter_docs.cc
          model/rotor_stations.cc model/whirl_arnoldi.cc
  PUBLIC studyrun::common Eigen3::Eigen PRIVATE fmt::fmt)
studyrun_module(analytic
  SOURCES analytic/analysis.cc analytic/anisotropy_coupling.cc analytic/directional_receptance.cc analytic/modal_analysis.cc
          analytic/receptance.cc analytic/stator_receptance.cc analytic/synchronous.cc
          analytic/whirl_bands.cc analytic/whip_diagnosis.cc analytic/whip_at_speed.cc analytic/receptance_matrix.cc
          analytic/contact_families.cc
          analytic/orbit.cc analytic/unbalance_response.cc analytic/static_deflection.cc
  PUBLIC studyrun::model PRIVATE Boost::headers fmt::fmt)
studyrun_module(transient
  SOURCES transient/contact_law.cc transient/rub_system.cc transient/run_result.cc transient/simulate.cc
          transient/massless_stator.cc transient/stator_dynamics.cc
          transient/spectrum.cc
  PUBLIC studyrun::model PRIVATE fmt::fmt)
target_compile_definitions(studyrun_model PUBLIC EIGEN_MPL2_ONLY)
studyrun_module(study
  SOURCES study/analysis_settings.cc study/case_encoding.cc study/diagnostics.cc study/plan.cc study/sampling.cc study/study_reader.cc
          study/value_forms.cc
  PUBLIC studyrun::analytic studyrun::transient PRIVATE yaml-cpp fmt::fmt Boost::headers OpenMP::OpenMP_CXX)
studyrun_module(results
  SOURCES results/case_result.cc results/sensitivity.cc
  PUBLIC studyrun::analytic studyrun::transient PRIVATE fmt::fmt)
studyrun_module(run
  SOURCES run/evaluate_case.cc run/preflight.cc run/preflight_analytic.cc run/preflight_modal.cc run/preflight_model.cc
          run/preflight_contacts.cc run/preflight_supports.cc run/preflight_transient.cc run/preflight_unbalance.cc run/refine.cc
          run/regime_words.cc run/runner.cc run/touch_advice.cc
  PUBLIC studyrun::study studyrun::results PRIVATE OpenMP::OpenMP_CXX Threads::Threads fmt::fmt)
studyrun_module(store
  SOURCES store/merge.cc store/result_reader.cc store/result_store.cc store/schema.cc store/sqlite.cc ${generated}/schema_sql.cc
          store/modal_rows.cc store/rotor_mode_rows.cc store/contact_rows.cc
  PUBLIC studyrun::results PRIVATE SQLite::SQLite3 fmt::fmt)

# The engine as one library for other projects: find_package(studyrun) and
# link studyrun::engine.
add_library(studyrun_engine INTERFACE)
add_library(studyrun::engine ALIAS studyrun_engine)
target_link_libraries(studyrun_engine INTERFACE ${STUDYRUN_MODULES})
set_target_properties(studyrun_engine PROPERTIES EXPORT_NAME engine)
set(STUDYRUN_MODULES ${STUDYRUN_MODULES} PARENT_SCOPE)

add_executable(studyrun cli/main.cc cli/commands.cc cli/program.cc cli/report.cc cli/sensitivity.cc cli/submit.cc
  cli/table_printer.cc)
target_link_libraries(studyrun PRIVATE studyrun::engine CLI11::CLI11 OpenMP::OpenMP_CXX fmt::fmt)
# `studyrun report` runs scripts/report: from the install (share/studyrun/scripts) or this source tree.
target_compile_definitions(studyrun PRIVATE STUDYRUN_SOURCE_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")

# Writes the documentation derived from the model's form (scripts/regenerate-docs).
add_executable(studyrun_docs cli/docs_main.cc)
target_link_libraries(studyrun_docs PRIVATE studyrun::model)
