# ri/: the RenderMan Interface layer. For now its texture services on OpenImageIO
# (sljit_texture). A build without OIIO (the AArch64 cross build of the core) skips ri/.
find_package(OpenImageIO 2.4 CONFIG QUIET)
if(NOT OpenImageIO_FOUND)
    message(STATUS "OpenImageIO not found: ri/ (textures, image output) is not built")
    return()
endif()

# OIIO's exported include directories name /usr/include/opencv4 even when OpenCV's headers
# are not installed (TOOLCHAIN.md); CMake refuses a missing one, so drop what does not exist.
get_target_property(SLJIT_OIIO_INCLUDES OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
if(SLJIT_OIIO_INCLUDES)
    set(SLJIT_OIIO_EXISTING_INCLUDES)
    foreach(dir IN LISTS SLJIT_OIIO_INCLUDES)
        if(EXISTS "${dir}" OR dir MATCHES "^\\$<")
            list(APPEND SLJIT_OIIO_EXISTING_INCLUDES "${dir}")
        endif()
    endforeach()
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${SLJIT_OIIO_EXISTING_INCLUDES}")
endif()

file(GLOB SLJIT_TEXTURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/texture/*.cpp)
list(FILTER SLJIT_TEXTURE_SOURCES EXCLUDE REGEX "_test\\.cpp$")
add_library(sljit_texture STATIC ${SLJIT_TEXTURE_SOURCES})
# Position-independent, and needing only header-only code of the core, so that the sljit
# tool's OIIO module (tools/CMakeLists.txt) can link it.
set_target_properties(sljit_texture PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(sljit_texture PUBLIC OpenImageIO::OpenImageIO)
target_include_directories(sljit_texture PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR})

if(NOT SLJIT_BUILD_TESTS)
    return()
endif()

# The tests' textures, made at build time by tests/textures/make_textures.sh.
find_program(SLJIT_OIIOTOOL oiiotool)
find_program(SLJIT_MAKETX maketx)
if(NOT SLJIT_OIIOTOOL OR NOT SLJIT_MAKETX)
    message(WARNING "oiiotool or maketx not found (openimageio-tools): texture tests are not built")
    return()
endif()
set(SLJIT_TEST_TEXTURE_DIR ${PROJECT_BINARY_DIR}/tests/textures)
set(SLJIT_TEST_TEXTURE_SCRIPT ${PROJECT_SOURCE_DIR}/tests/textures/make_textures.sh)
set(SLJIT_TEST_TEXTURES checker.tx blocks.tx latlong.tx depth.tx depth.exr nomatrix.exr)
list(TRANSFORM SLJIT_TEST_TEXTURES PREPEND ${SLJIT_TEST_TEXTURE_DIR}/)
add_custom_command(OUTPUT ${SLJIT_TEST_TEXTURES}
    COMMAND sh ${SLJIT_TEST_TEXTURE_SCRIPT} ${SLJIT_TEST_TEXTURE_DIR} > /dev/null
    DEPENDS ${SLJIT_TEST_TEXTURE_SCRIPT}
    COMMENT "Making the test textures")
add_custom_target(sljit_test_textures DEPENDS ${SLJIT_TEST_TEXTURES})

find_package(GTest CONFIG REQUIRED)
include(GoogleTest)
file(GLOB SLJIT_TEXTURE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/texture/*_test.cpp)
add_executable(sljit_texture_tests ${SLJIT_TEXTURE_TESTS})
target_link_libraries(sljit_texture_tests PRIVATE sljit_texture sljit_interp sljit_frontend
                      GTest::gtest_main)
target_compile_definitions(sljit_texture_tests PRIVATE
    SLJIT_TEST_TEXTURE_DIR="${SLJIT_TEST_TEXTURE_DIR}")
add_dependencies(sljit_texture_tests sljit_test_textures)
gtest_discover_tests(sljit_texture_tests DISCOVERY_TIMEOUT 60)

# `sljit run` with textures and -o, as a user runs it: the tool, then OIIO reads the image.
add_executable(sljit_texture_cli_tests ${PROJECT_SOURCE_DIR}/tests/textures/cli_image_test.cpp)
target_link_libraries(sljit_texture_cli_tests PRIVATE OpenImageIO::OpenImageIO GTest::gtest_main)
target_compile_definitions(sljit_texture_cli_tests PRIVATE
    SLJIT_TEST_TEXTURE_DIR="${SLJIT_TEST_TEXTURE_DIR}"
    SLJIT_TOOL="$<TARGET_FILE:sljit>"
    SLJIT_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/cli_image_test")
add_dependencies(sljit_texture_cli_tests sljit_test_textures sljit)
gtest_discover_tests(sljit_texture_cli_tests DISCOVERY_TIMEOUT 60)
