# tests/check_fmus/: variants of the Decay FMU (decay.c, plain C with only the FMI 2.0 headers, as a
# third-party tool writes one) for the tests of `flexarm check`, each made for one behaviour of the
# checker: a default experiment of 10^6 steps, a hang or a crash in a forbidden call only, a Model
# Exchange FMU, a state restored to 1e-7 relative. Packaged into this folder's fmus/ the way any
# tool packages an FMU: modelDescription.xml and binaries/linux64/decay.so, zipped.
set(FLEXARM_CHECK_FMU_DIR ${CMAKE_CURRENT_BINARY_DIR}/fmus CACHE INTERNAL "Folder of the checker's Decay test FMUs")
add_custom_target(flexarm_check_fmus)

# flexarm_add_decay_fmu(<name> [MODEL_EXCHANGE] [STOP_TIME t] [STEP_SIZE h] [DEFINES <DECAY_...>])
function(flexarm_add_decay_fmu name)
  cmake_parse_arguments(ARG "MODEL_EXCHANGE" "STOP_TIME;STEP_SIZE" "DEFINES" ${ARGN})
  # A GUID of its own for each variant, the same on every build.
  string(MD5 hash ${name})
  string(SUBSTRING ${hash} 0 12 tail)
  set(DECAY_GUID "{d3ca7e57-0000-4000-8000-${tail}}")
  set(DECAY_STOP_TIME 2)
  set(DECAY_STEP_SIZE 0.01)
  if(ARG_STOP_TIME)
    set(DECAY_STOP_TIME ${ARG_STOP_TIME})
  endif()
  if(ARG_STEP_SIZE)
    set(DECAY_STEP_SIZE ${ARG_STEP_SIZE})
  endif()
  set(defines ${ARG_DEFINES})
  if(ARG_MODEL_EXCHANGE)
    set(DECAY_INTERFACE ModelExchange)
    set(DECAY_INTERFACE_ATTRIBUTES "completedIntegratorStepNotNeeded=\"true\"")
    list(APPEND defines DECAY_MODEL_EXCHANGE)
  else()
    set(DECAY_INTERFACE CoSimulation)
    set(DECAY_INTERFACE_ATTRIBUTES
        "canHandleVariableCommunicationStepSize=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\"")
  endif()
  set(staging ${CMAKE_CURRENT_BINARY_DIR}/staging/${name})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/modelDescription.xml.in ${staging}/modelDescription.xml @ONLY)
  add_library(${name}_binary SHARED ${CMAKE_CURRENT_SOURCE_DIR}/decay.c)
  set_target_properties(${name}_binary PROPERTIES
    PREFIX "" OUTPUT_NAME decay
    LIBRARY_OUTPUT_DIRECTORY ${staging}/binaries/linux64
    C_VISIBILITY_PRESET hidden)
  target_compile_definitions(${name}_binary PRIVATE "DECAY_GUID=\"${DECAY_GUID}\"" ${defines})
  target_link_libraries(${name}_binary PRIVATE flexarm_fmi2_headers flexarm_warnings m)
  set(fmu ${FLEXARM_CHECK_FMU_DIR}/${name}.fmu)
  add_custom_command(OUTPUT ${fmu}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${FLEXARM_CHECK_FMU_DIR}
    COMMAND ${CMAKE_COMMAND} -E rm -f ${fmu}
    COMMAND ${CMAKE_COMMAND} -E tar cf ${fmu} --format=zip modelDescription.xml binaries
    WORKING_DIRECTORY ${staging}
    DEPENDS ${staging}/modelDescription.xml ${name}_binary
    COMMENT "Packaging test FMU ${name}.fmu"
    VERBATIM)
  add_custom_target(${name}_fmu DEPENDS ${fmu})
  add_dependencies(flexarm_check_fmus ${name}_fmu)
endfunction()

flexarm_add_decay_fmu(decay)
flexarm_add_decay_fmu(decay_million_steps STOP_TIME 1 STEP_SIZE 1e-6)
flexarm_add_decay_fmu(decay_hangs_after_terminate DEFINES DECAY_HANGS_AFTER_TERMINATE)
flexarm_add_decay_fmu(decay_hangs_on_forbidden_calls DEFINES DECAY_HANGS_ON_FORBIDDEN_CALLS)
flexarm_add_decay_fmu(decay_crashes_after_terminate DEFINES DECAY_CRASHES_AFTER_TERMINATE)
flexarm_add_decay_fmu(decay_restores_nearly DEFINES DECAY_RESTORES_NEARLY)
flexarm_add_decay_fmu(decay_model_exchange MODEL_EXCHANGE)
