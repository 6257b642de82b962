# tools/scenarios/: the shipped systems. Each .ssd names its FMUs relative to itself as
# "../fmus/<id>.fmu", so the build copies every scenario into ${PROJECT_BINARY_DIR}/scenarios,
# next to ${FLEXARM_FMU_OUTPUT_DIR} (= ${PROJECT_BINARY_DIR}/fmus), where that path resolves:
#   build/tools/flexarm run build/scenarios/bang_bang_open_loop.ssd
# configure_file re-copies a scenario whenever it changes; the glob picks up new ones. Each is also
# packed with its FMUs into ${FLEXARM_SCENARIO_DIR}/<name>.ssp (flexarm pack), one file to share:
#   build/tools/flexarm run build/scenarios/lqr_30deg.ssp
set(FLEXARM_SCENARIO_DIR ${PROJECT_BINARY_DIR}/scenarios CACHE INTERNAL
    "Folder of the shipped scenarios in the build tree, a sibling of the FMU folder")
get_filename_component(fmu_parent ${FLEXARM_FMU_OUTPUT_DIR} DIRECTORY)
get_filename_component(fmu_folder ${FLEXARM_FMU_OUTPUT_DIR} NAME)
if(NOT fmu_parent STREQUAL PROJECT_BINARY_DIR OR NOT fmu_folder STREQUAL "fmus")
  message(WARNING "tools/scenarios: the scenarios refer to ../fmus/, but FMUs are written to "
                  "${FLEXARM_FMU_OUTPUT_DIR}")
endif()
file(GLOB scenarios CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.ssd)
# Named parameter sets beside them (flexarm run ... --parameters build/scenarios/<name>.ssv).
file(GLOB parameter_sets CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.ssv)
foreach(scenario ${scenarios} ${parameter_sets})
  get_filename_component(name ${scenario} NAME)
  configure_file(${scenario} ${FLEXARM_SCENARIO_DIR}/${name} COPYONLY)
endforeach()

# The packages: packed from the copies above, where ../fmus/ resolves, by the built program; every
# scenario depends on every project FMU (they share the plant, and a package is cheap to redo).
get_property(scenario_fmu_ids GLOBAL PROPERTY FLEXARM_FMUS)
set(scenario_fmu_targets)
set(scenario_fmu_files)
foreach(id ${scenario_fmu_ids})
  list(APPEND scenario_fmu_targets ${id}_fmu)
  list(APPEND scenario_fmu_files ${FLEXARM_FMU_OUTPUT_DIR}/${id}.fmu)
endforeach()
set(scenario_packages)
foreach(scenario ${scenarios})
  get_filename_component(stem ${scenario} NAME_WE)
  set(package ${FLEXARM_SCENARIO_DIR}/${stem}.ssp)
  add_custom_command(OUTPUT ${package}
    COMMAND $<TARGET_FILE:flexarm> pack ${FLEXARM_SCENARIO_DIR}/${stem}.ssd -o ${package}
    DEPENDS flexarm ${FLEXARM_SCENARIO_DIR}/${stem}.ssd ${scenario_fmu_targets} ${scenario_fmu_files}
    COMMENT "Packing scenarios/${stem}.ssp"
    VERBATIM)
  list(APPEND scenario_packages ${package})
endforeach()
add_custom_target(flexarm_scenario_packages ALL DEPENDS ${scenario_packages})
