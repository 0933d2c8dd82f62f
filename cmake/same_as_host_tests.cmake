# In the AArch64 build: one test per shader that runs it with the float interpreter here (under
# qemu) and with a host-built sljit, and wants the same bits (same_as_host.cmake). Surfaces run
# lit, so illuminance, specular and the lights' own code are compared too. tools/test passes
# SLJIT_HOST_SLJIT; without it there are no such tests.
if(NOT CMAKE_CROSSCOMPILING OR NOT TARGET sljit)
    return()
endif()
set(SLJIT_HOST_SLJIT "" CACHE FILEPATH "A host-built sljit whose results the cross build must match")
if(NOT SLJIT_HOST_SLJIT)
    return()
endif()

set(SLJIT_SHADERS ${PROJECT_SOURCE_DIR}/shadeops/shaders)
file(GLOB_RECURSE SLJIT_SAME_AS_HOST_SHADERS CONFIGURE_DEPENDS
    ${SLJIT_SHADERS}/*.sl ${PROJECT_SOURCE_DIR}/tests/shaders/*.sl)
list(FILTER SLJIT_SAME_AS_HOST_SHADERS EXCLUDE REGEX "/include/")
# 13x7: not a multiple of any vector width, so the tails are covered once backends share this.
set(SLJIT_SAME_AS_HOST_LIGHTS
    --light ${SLJIT_SHADERS}/ambientlight.sl
    --light ${SLJIT_SHADERS}/pointlight.sl:from=0.5,0.5,0
    --light ${SLJIT_SHADERS}/distantlight.sl:to=0.3,-0.4,1
    --light ${SLJIT_SHADERS}/spotlight.sl:from=0,0,-1,to=0,0,1)

foreach(shader IN LISTS SLJIT_SAME_AS_HOST_SHADERS)
    file(RELATIVE_PATH name ${PROJECT_SOURCE_DIR} ${shader})
    set(args run ${shader} --grid 13x7)
    get_filename_component(dir ${shader} DIRECTORY)
    if(IS_DIRECTORY ${dir}/include)
        list(APPEND args -I ${dir}/include)
    endif()
    # What each kind of shader computes: a surface runs lit, so illuminance, specular and
    # the lights' own code are compared too; Oi only where the shader mentions it.
    file(STRINGS ${shader} surface_line REGEX "^[ \t]*surface[ \t]")
    file(STRINGS ${shader} light_line REGEX "^[ \t]*light[ \t]")
    file(STRINGS ${shader} displacement_line REGEX "^[ \t]*displacement[ \t]")
    file(STRINGS ${shader} oi_line REGEX "Oi")
    if(surface_line)
        if(oi_line)
            list(APPEND args --vars Ci,Oi)
        endif()
        list(APPEND args ${SLJIT_SAME_AS_HOST_LIGHTS})
    elseif(light_line)
        # L is a variable of the light only where illuminate sets it.
        file(STRINGS ${shader} illuminate_line REGEX "illuminate")
        if(illuminate_line)
            list(APPEND args --vars Cl,L)
        else()
            list(APPEND args --vars Cl)
        endif()
    elseif(displacement_line)
        list(APPEND args --vars P,N)
    endif()
    # Quoted, each list stays one -D argument.
    add_test(NAME same_as_host/${name}
        COMMAND ${CMAKE_COMMAND} -DHOST_SLJIT=${SLJIT_HOST_SLJIT} -DTARGET_SLJIT=$<TARGET_FILE:sljit>
                "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}" "-DARGS=${args}"
                -P ${CMAKE_CURRENT_LIST_DIR}/same_as_host.cmake)
    set_tests_properties(same_as_host/${name} PROPERTIES SKIP_REGULAR_EXPRESSION "same_as_host: skipped")
endforeach()
