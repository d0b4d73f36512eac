# Runs lupdate as the update_translations target does, but on copies of the
# .ts files, and fails when it changes any of them: then a text in the
# sources was added, changed or removed without `cmake --build build --target
# update_translations` (and its translations) following.
#
#   cmake -DLUPDATE=... -DGENERATE_PROJECT=.../GenerateLUpdateProject.cmake
#         -DPROJECT_BINARY_DIR=... -DWORK_DIR=... -DLUPDATE_OPTIONS=...
#         -DPLURALS_OPTIONS=... -P CheckUpToDate.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(stale "")
# texsketch_app: ja, de; texsketch_i18n: the English plural forms.
foreach(target texsketch_app texsketch_i18n)
    set(project_cmake "${PROJECT_BINARY_DIR}/app/.lupdate/${target}_project.cmake")
    if(NOT EXISTS "${project_cmake}")
        message(FATAL_ERROR "No lupdate project ${project_cmake}: configure the build first.")
    endif()
    include("${project_cmake}") # lupdate_translations: the .ts files
    execute_process(COMMAND "${CMAKE_COMMAND}" "-DIN_FILE=${project_cmake}" "-DOUT_FILE=${WORK_DIR}/${target}.json"
                            -P "${GENERATE_PROJECT}"
                    RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "Could not write the lupdate project for ${target}.")
    endif()
    set(options ${LUPDATE_OPTIONS})
    if(target STREQUAL "texsketch_i18n")
        list(APPEND options ${PLURALS_OPTIONS})
    endif()
    set(copies "")
    foreach(ts IN LISTS lupdate_translations)
        get_filename_component(name "${ts}" NAME)
        file(COPY_FILE "${ts}" "${WORK_DIR}/${name}")
        list(APPEND copies "${WORK_DIR}/${name}")
    endforeach()
    execute_process(COMMAND "${LUPDATE}" -project "${WORK_DIR}/${target}.json" ${options} -ts ${copies}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    message("lupdate (${target}):\n${out}${err}")
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "lupdate failed for ${target}.")
    endif()
    foreach(ts IN LISTS lupdate_translations)
        get_filename_component(name "${ts}" NAME)
        execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${ts}" "${WORK_DIR}/${name}" RESULT_VARIABLE differs)
        if(NOT differs EQUAL 0)
            list(APPEND stale "${name}")
        endif()
    endforeach()
endforeach()
if(stale)
    list(JOIN stale ", " stale)
    message(FATAL_ERROR "Not up to date with the sources: ${stale}. Run `cmake --build build --target "
                        "update_translations`, translate what it marks unfinished, and commit the .ts files "
                        "(the updated copies are in ${WORK_DIR}).")
endif()
message("The translation files are up to date with the sources.")
