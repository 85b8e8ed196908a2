cmake_minimum_required(VERSION 3.25)
project(ffl VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(FFL_BUILD_TOOLS "Build the ffl command-line tool (needs OSMesa for --reference)" ON)
option(FFL_BUILD_COMPAT_TESTS "Build the Catch2 tests, including the OSMesa diffs" ON)

set(FFL_CORE_SOURCES
  lib/state/state.cpp
  lib/state/context.cpp
  lib/state/display_lists.cpp
  lib/state/vertex_arrays.cpp
  lib/state/evaluators.cpp
  lib/key/key.cpp
  lib/glsl/generator.cpp
  lib/glsl/pass_through.cpp
  lib/glsl/texture_generation.cpp
  lib/glsl/texture_env.cpp
  lib/glsl/uniforms.cpp
  lib/glsl/sweep.cpp
  lib/capi/gl.cpp
  lib/cpu/reference.cpp
  lib/script/parser.cpp
  lib/script/replay.cpp
  lib/script/glu.cpp
  lib/script/glu_quadrics.cpp
  lib/script/glut_shapes.cpp
  lib/script/capture.cpp
)

# ---------------------------------------------------------------- WebAssembly (./run web)
# Under emscripten only the core library (less the batch lighter: no threads, no SIMD kernels)
# and its interface lib/web/ffl_web.cpp are built, into ffl_web.js: one file, the wasm inside.
if(EMSCRIPTEN)
  # GLM is headers only; the host's are used through a directory holding just them, so that no
  # other host header shadows emscripten's.
  set(FFL_GLM_INCLUDE_DIR /usr/include CACHE PATH "The directory that holds glm/glm.hpp")
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/glm-only)
  file(CREATE_LINK ${FFL_GLM_INCLUDE_DIR}/glm ${CMAKE_BINARY_DIR}/glm-only/glm SYMBOLIC)
  configure_file(lib/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/ffl/version.h @ONLY)
  add_executable(ffl_web ${FFL_CORE_SOURCES} lib/web/ffl_web.cpp)
  target_include_directories(ffl_web PRIVATE include lib ${CMAKE_CURRENT_BINARY_DIR}/include)
  target_include_directories(ffl_web SYSTEM PRIVATE ${CMAKE_BINARY_DIR}/glm-only)
  target_compile_options(ffl_web PRIVATE -Wall -Wextra)
  target_link_options(ffl_web PRIVATE -sMODULARIZE=1 -sEXPORT_NAME=createFfl -sSINGLE_FILE=1 -sALLOW_MEMORY_GROWTH=1
    -sENVIRONMENT=web,node -sEXPORTED_FUNCTIONS=_ffl_web_frame,_ffl_web_shade,_ffl_web_sweep,_ffl_web_version
    -sEXPORTED_RUNTIME_METHODS=ccall,FS -sFORCE_FILESYSTEM=1)
  return()
endif()

find_package(glm REQUIRED)
include(GNUInstallDirs)

# ---------------------------------------------------------------- core library: GLM + std only
add_library(ffl ${FFL_CORE_SOURCES})
add_library(ffl::ffl ALIAS ffl)

# The batch kernel is one source compiled per instruction set; lib/cpu/batch.cpp dispatches.
option(FFL_ENABLE_SIMD "Compile the batch kernel for AVX2 and AVX-512 too (x86-64)" ON)
target_sources(ffl PRIVATE lib/cpu/batch.cpp lib/cpu/batch_kernel_baseline.cpp)
set(FFL_KERNEL_FLAGS -O3 -fno-math-errno -fno-trapping-math)
set_source_files_properties(lib/cpu/batch_kernel_baseline.cpp PROPERTIES COMPILE_OPTIONS "${FFL_KERNEL_FLAGS}")
if(FFL_ENABLE_SIMD AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_sources(ffl PRIVATE lib/cpu/batch_kernel_avx2.cpp lib/cpu/batch_kernel_avx512.cpp)
  set_source_files_properties(lib/cpu/batch_kernel_avx2.cpp PROPERTIES
    COMPILE_OPTIONS "${FFL_KERNEL_FLAGS};-mavx2;-mfma")
  set_source_files_properties(lib/cpu/batch_kernel_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "${FFL_KERNEL_FLAGS};-mavx512f;-mavx512vl;-mavx512dq;-mavx512bw;-mfma;-mprefer-vector-width=512")
  target_compile_definitions(ffl PRIVATE FFL_HAVE_X86_KERNELS)
endif()
find_package(Threads REQUIRED)
target_link_libraries(ffl PUBLIC Threads::Threads glm::glm)
# The headers are C++20 (the C API's are plain C): say so to every target that links ffl.
target_compile_features(ffl PUBLIC cxx_std_20)
configure_file(lib/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/ffl/version.h @ONLY)
target_include_directories(ffl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(ffl PRIVATE lib)
target_compile_options(ffl PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(ffl PROPERTIES POSITION_INDEPENDENT_CODE ON)

# ---------------------------------------------------------------- GL-facing libraries
# ffl_render: OSMesa's fixed function as the reference (feedback, VBO throughput), ffl's GLSL drawn
# in OSMesa or EGL, float read-back and PNGs. ffl_draw: the C API's capture drawn through it. Only
# these (and what links them: the command line, the tests, the samples) see GL.
option(FFL_BUILD_DRAW "Build ffl_render and ffl_draw (need OSMesa, EGL and libpng)" ON)
if(FFL_BUILD_TOOLS OR FFL_BUILD_COMPAT_TESTS)
  set(FFL_BUILD_DRAW ON)
endif()
if(FFL_BUILD_DRAW)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
  find_package(PNG REQUIRED)
  add_library(ffl_render
    lib/render/osmesa_reference.cpp
    lib/render/render.cpp
    lib/render/shade.cpp
    lib/render/osmesa_throughput.cpp
    lib/render/draws.cpp
  )
  add_library(ffl::render ALIAS ffl_render)
  # Its headers are the project's own (tools, tests, samples include "render/render.h"); the
  # installed library carries them as ffl_draw's implementation only.
  target_include_directories(ffl_render PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/lib>)
  target_link_libraries(ffl_render PUBLIC ffl PRIVATE PkgConfig::OSMESA PkgConfig::EGL PNG::PNG)
  target_compile_options(ffl_render PRIVATE -Wall -Wextra)
  set_target_properties(ffl_render PROPERTIES EXPORT_NAME render POSITION_INDEPENDENT_CODE ON)

  add_library(ffl_draw lib/draw/gl_draw.cpp lib/draw/glut.cpp)
  add_library(ffl::draw ALIAS ffl_draw)
  target_link_libraries(ffl_draw PUBLIC ffl PRIVATE ffl_render)
  target_compile_options(ffl_draw PRIVATE -Wall -Wextra)
  set_target_properties(ffl_draw PROPERTIES EXPORT_NAME draw POSITION_INDEPENDENT_CODE ON)
endif()

# The live libGL (libffl_gl.so): GL's entry points for what ffl models, drawing each primitive with
# ffl's generated program in the calling program's own context (LD_PRELOAD, or linked in place
# of -lGL); every other call goes to the system's libGL, opened with dlopen, not linked.
option(FFL_BUILD_LIVE "Build libffl_gl.so, the live libGL (needs the GL, GLX and EGL headers)" ON)
# Built with the drawing libraries (the fuzzing build leaves both out).
if(FFL_BUILD_LIVE AND FFL_BUILD_DRAW)
  add_library(ffl_gl SHARED lib/live/driver.cpp lib/live/live_context.cpp lib/live/drawer.cpp lib/live/exports.cpp
                            lib/live/forward.cpp lib/live/pixels.cpp)
  target_include_directories(ffl_gl PRIVATE lib)
  # A stub for every other function of the system's libGL, so that -lffl_gl can replace -lGL.
  find_library(FFL_SYSTEM_LIBGL NAMES libGL.so.1 GL)
  if(FFL_SYSTEM_LIBGL AND CMAKE_NM AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
    include(cmake/live_forwards.cmake)
    ffl_write_live_forwards(${FFL_SYSTEM_LIBGL} ${CMAKE_BINARY_DIR}/generated)
    enable_language(ASM)
    target_sources(ffl_gl PRIVATE ${CMAKE_BINARY_DIR}/generated/live_forward_stubs.S)
    target_include_directories(ffl_gl PRIVATE ${CMAKE_BINARY_DIR}/generated)
    target_compile_definitions(ffl_gl PRIVATE FFL_LIVE_FORWARD_STUBS)
    message(STATUS "libffl_gl: forwarding stubs for the ${FFL_LIVE_FORWARD_COUNT} functions of ${FFL_SYSTEM_LIBGL}")
  else()
    message(STATUS "libffl_gl: no forwarding stubs (x86-64 and the system's libGL only): preload it, or link it before -lGL")
  endif()
  target_link_libraries(ffl_gl PRIVATE ffl ${CMAKE_DL_LIBS})
  target_compile_options(ffl_gl PRIVATE -Wall -Wextra)
  target_link_options(ffl_gl PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/lib/live/exports.map)
  if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    target_link_options(ffl_gl PRIVATE -Wl,--no-undefined)  # a sanitizer's runtime comes with the program
  endif()
  set_target_properties(ffl_gl PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lib/live/exports.map
                                          VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  install(TARGETS ffl_gl LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()

# Classic GL 1.x programs, each built twice from one source: against OSMesa's GL, and against
# ffl's drop-in header (FFL_DROP_IN). Each writes PNGs into the directory it is given.
option(FFL_BUILD_SAMPLES "Build the legacy sample programs both ways" ON)
if(FFL_BUILD_SAMPLES AND FFL_BUILD_TOOLS)
  set(FFL_SAMPLES directional_light materials color_material moving_light spotlights two_sided)
  foreach(sample ${FFL_SAMPLES})
    add_executable(sample_${sample}_osmesa samples/legacy/${sample}.c samples/legacy/geometry.c samples/legacy/main_osmesa.cpp)
    target_include_directories(sample_${sample}_osmesa PRIVATE samples/legacy)
    target_link_libraries(sample_${sample}_osmesa PRIVATE ffl_render m)
    add_executable(sample_${sample}_ffl samples/legacy/${sample}.c samples/legacy/geometry.c samples/legacy/main_ffl.cpp)
    target_include_directories(sample_${sample}_ffl PRIVATE samples/legacy)
    target_compile_definitions(sample_${sample}_ffl PRIVATE FFL_DROP_IN)
    target_link_libraries(sample_${sample}_ffl PRIVATE ffl_draw m)
    set_target_properties(sample_${sample}_osmesa sample_${sample}_ffl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/samples)
  endforeach()
endif()

# Ordinary GLUT programs (samples/glut), each built twice from one unedited source: against
# Debian's freeglut and libGL (run in a real window on Xvfb by the corpus test), and against
# ffl_draw with ffl's include/ffl/compat first on the include path.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(FFL_FREEGLUT QUIET glut gl glu)
endif()
option(FFL_BUILD_GLUT_CORPUS "Build the GLUT corpus against freeglut and against ffl" ON)
if(FFL_BUILD_GLUT_CORPUS AND FFL_BUILD_TOOLS AND FFL_FREEGLUT_FOUND)
  file(GLOB FFL_GLUT_PROGRAMS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/samples/glut/*.c)
  foreach(source ${FFL_GLUT_PROGRAMS})
    get_filename_component(name ${source} NAME_WE)
    add_executable(glut_${name}_freeglut ${source})
    target_include_directories(glut_${name}_freeglut PRIVATE ${FFL_FREEGLUT_INCLUDE_DIRS})
    target_link_libraries(glut_${name}_freeglut PRIVATE ${FFL_FREEGLUT_LIBRARIES} m)
    add_executable(glut_${name}_ffl ${source})
    target_include_directories(glut_${name}_ffl BEFORE PRIVATE include/ffl/compat)
    target_link_libraries(glut_${name}_ffl PRIVATE ffl_draw m)
    set_target_properties(glut_${name}_ffl PROPERTIES LINKER_LANGUAGE CXX)  # ffl_draw is C++
    set_target_properties(glut_${name}_freeglut glut_${name}_ffl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/glut)
    # And linked with -lffl_gl where the freeglut build has -lGL (libffl_gl's forwarding stubs).
    if(TARGET ffl_gl AND FFL_LIVE_FORWARD_COUNT AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
      set(libraries_without_gl ${FFL_FREEGLUT_LIBRARIES})
      list(REMOVE_ITEM libraries_without_gl GL)
      add_executable(glut_${name}_linked ${source})
      target_include_directories(glut_${name}_linked PRIVATE ${FFL_FREEGLUT_INCLUDE_DIRS})
      target_link_libraries(glut_${name}_linked PRIVATE ffl_gl ${libraries_without_gl} m)
      set_target_properties(glut_${name}_linked PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/glut)
    endif()
  endforeach()
  # The live benchmark's programs that are not in the corpus (live_bench.sh), freeglut builds only.
  add_executable(bench_teapots_freeglut bench/glut/teapots.c)
  target_include_directories(bench_teapots_freeglut PRIVATE ${FFL_FREEGLUT_INCLUDE_DIRS})
  target_link_libraries(bench_teapots_freeglut PRIVATE ${FFL_FREEGLUT_LIBRARIES} m)
  # And the live libGL's own GLUT programs, freeglut builds only (check_live.sh): textures; fog,
  # a clip plane and two-sided lighting switched within a frame; driver state set in lists.
  foreach(name textured fog_clip list_state list_pixels forms texgen unlit fog_alpha multitexture)
    add_executable(live_${name}_freeglut compat_tests/live/${name}.c)
    target_include_directories(live_${name}_freeglut PRIVATE ${FFL_FREEGLUT_INCLUDE_DIRS})
    target_link_libraries(live_${name}_freeglut PRIVATE ${FFL_FREEGLUT_LIBRARIES} m)
    set_target_properties(live_${name}_freeglut PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/glut)
  endforeach()
  set_target_properties(bench_teapots_freeglut PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/glut)
  # Preloaded into the freeglut builds: reads each frame back from the window before it is
  # swapped. And the image diff that compares it with ffl's frame.
  add_library(ffl_grab_frame SHARED compat_tests/glut/grab_frame.c)
  target_link_libraries(ffl_grab_frame PRIVATE ${FFL_FREEGLUT_LIBRARIES} PNG::PNG dl)
  add_executable(ffl_image_diff compat_tests/glut/image_diff.cpp)
  # Every GLU quadric and freeglut shape against libGLU's and freeglut's own calls.
  add_executable(ffl_shape_check compat_tests/glut/check_shapes.cpp)
  target_include_directories(ffl_shape_check PRIVATE ${FFL_FREEGLUT_INCLUDE_DIRS})
  target_link_libraries(ffl_shape_check PRIVATE ffl ${FFL_FREEGLUT_LIBRARIES})
  target_link_libraries(ffl_image_diff PRIVATE ffl_render)
  set_target_properties(ffl_grab_frame ffl_image_diff ffl_shape_check PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/glut
                        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/glut)
endif()

if(FFL_BUILD_TOOLS)
  add_executable(ffl_cli tools/ffl/main.cpp tools/ffl/bench.cpp tools/ffl/bench_draws.cpp tools/ffl/glm_baseline.cpp tools/ffl/glsl_commands.cpp
    tools/ffl/render_commands.cpp tools/ffl/report.cpp
    tools/ffl/stability.cpp tools/ffl/webgl_command.cpp)
  set_target_properties(ffl_cli PROPERTIES OUTPUT_NAME ffl)
  target_link_libraries(ffl_cli PRIVATE ffl_render)
  target_compile_options(ffl_cli PRIVATE -Wall -Wextra)
  # `ffl webgl` inlines the page's drawer (lib/web/page.js) and finds the WebAssembly module
  # that ./run web builds (build-web/ffl_web.js) unless told otherwise.
  set(FFL_WEB_BUILD_DIR ${CMAKE_CURRENT_SOURCE_DIR}/build-web CACHE PATH "Where ./run web builds ffl_web.js")
  file(READ lib/web/page.js FFL_WEB_PAGE_JS)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/generated/web_page.h.in
       "// Generated from lib/web/page.js by CMake.\n#pragma once\ninline constexpr const char* kWebPageJs = R\"ffl_page(@FFL_WEB_PAGE_JS@)ffl_page\";\n")
  configure_file(${CMAKE_CURRENT_BINARY_DIR}/generated/web_page.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/web_page.h @ONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS lib/web/page.js)
  target_include_directories(ffl_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
  target_compile_definitions(ffl_cli PRIVATE FFL_WEB_MODULE_DEFAULT="${FFL_WEB_BUILD_DIR}/ffl_web.js")
endif()

if(FFL_BUILD_COMPAT_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_executable(ffl_tests
    compat_tests/main.cpp
    compat_tests/unit/test_state.cpp
    compat_tests/unit/test_cpu.cpp
    compat_tests/unit/test_script.cpp
    compat_tests/unit/test_batch.cpp
    compat_tests/unit/test_batch_plans.cpp
    compat_tests/unit/test_threads.cpp
    compat_tests/unit/test_capi.cpp
    compat_tests/unit/test_display_lists.cpp
    compat_tests/unit/test_attrib.cpp
    compat_tests/unit/test_vertex_arrays.cpp
    compat_tests/unit/test_evaluators.cpp
    compat_tests/unit/test_stability.cpp
    compat_tests/glsl/test_glsl_generator.cpp
    compat_tests/glsl/test_glsl_mesa.cpp
    compat_tests/harness/random_scene.cpp
    compat_tests/mesa/test_mesa_features.cpp
    compat_tests/mesa/test_mesa_random.cpp
  )
  target_include_directories(ffl_tests PRIVATE compat_tests)
  target_link_libraries(ffl_tests PRIVATE ffl_render Catch2::Catch2)
  target_compile_definitions(ffl_tests PRIVATE FFL_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    FFL_REPORT_PATH="${CMAKE_BINARY_DIR}/measurements.txt")
  catch_discover_tests(ffl_tests)

  if(FFL_BUILD_TOOLS)
    # The CLI itself, on every bundled scene, each way (the numbers are checked in [mesa] and [batch] tests).
    file(GLOB FFL_SCENES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/samples/scripts/*.glc)
    foreach(scene ${FFL_SCENES})
      get_filename_component(name ${scene} NAME_WE)
      add_test(NAME "cli.shade.${name}" COMMAND ffl_cli shade ${scene} --strict)
      add_test(NAME "cli.shade_fast.${name}" COMMAND ffl_cli shade ${scene} --precision fast --strict)
      add_test(NAME "cli.shade_osmesa.${name}" COMMAND ffl_cli shade ${scene} --reference osmesa --strict)
    endforeach()
    # Evaluated vertices are drawn inside GL, where feedback cannot read them one by one: the
    # OSMesa reference says so (the scene's image is compared in the [eval] test instead).
    set_tests_properties(cli.shade_osmesa.evaluators PROPERTIES PASS_REGULAR_EXPRESSION "drawn inside GL, out of feedback's reach")
    add_test(NAME cli.help COMMAND ffl_cli help)
    # Bad input gets a located error and exit 2; --version names the Mesa found.
    add_test(NAME cli.errors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compat_tests/cli/check_errors.sh $<TARGET_FILE:ffl_cli>)
    add_test(NAME cli.glsl_precompile COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compat_tests/cli/check_precompile.sh
             $<TARGET_FILE:ffl_cli> ${CMAKE_CURRENT_SOURCE_DIR}/samples/scripts ${CMAKE_BINARY_DIR}/glsl_precompile)
    # Installed into a fresh prefix, the README's three examples build and agree (as a user builds
    # them). Not in sanitizer builds, whose libraries a user's plain compiler flags cannot link.
    if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
      add_test(NAME consumer.install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compat_tests/consumer/check_install.sh
               ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
    endif()
    # `ffl bench --json` keeps DESIGN.md section 5's fields: 4 single-state configurations x
    # (OSMesa, GLSL per vertex and per fragment, GLM, 3 tiers x 1 and 2 threads) rows and 3
    # draw-by-draw ones x (OSMesa VBO and immediate, exact, C API, GLSL), every error measured,
    # each row's two rounds, and beside them the CSV and the plot (a spread bar per one-thread row).
    add_test(NAME cli.bench_json COMMAND bash -c
             "set -e; out=$('$<TARGET_FILE:ffl_cli>' bench --json --vertices 4096 --repetitions 1 --rounds 2 --out '${CMAKE_BINARY_DIR}/bench_smoke');
              for f in config tier threads mvertices_per_s osmesa_mvertices_per_s max_abs_error unit; do
                test $(grep -c \"\\\"$f\\\": \" <<<\"$out\") -eq 64 || { echo \"field $f: not in 64 rows\"; exit 1; }; done;
              test $(grep -c '\"unit\": \"fragments\"' <<<\"$out\") -eq 4;
              test $(grep -Ec '\"round_mvertices_per_s\": \\[[0-9.e+-]+, [0-9.e+-]+\\]' <<<\"$out\") -eq 64;
              ! grep -Eq 'nan|inf|\"max_abs_error\": -' <<<\"$out\";
              test $(grep -o \"stroke='#999'\" '${CMAKE_BINARY_DIR}/bench_smoke/bench.svg' | wc -l) -eq 52;
              test $(wc -l < '${CMAKE_BINARY_DIR}/bench_smoke/bench.csv') -eq 65")
    # The draw-by-draw configurations: their five rows each, every path within 1e-4 of long double
    # on the sampled draws (OSMesa's and the GLSL's read back per vertex under each draw's state).
    add_test(NAME cli.bench_draws COMMAND bash -c
             "set -e; out=$('$<TARGET_FILE:ffl_cli>' bench --json --config draws100,draws24,keys64,gears3 --vertices 6400 --repetitions 1 --rounds 1 --out '${CMAKE_BINARY_DIR}/bench_draws');
              for t in osmesa osmesa-immediate exact capi glsl-vertex glsl-vertex-uber; do
                test $(grep -c \"\\\"tier\\\": \\\"$t\\\"\" <<<\"$out\") -eq 4 || { echo \"tier $t: not in 4 rows\"; exit 1; }; done;
              test $(grep -c '\"config\": ' <<<\"$out\") -eq 24;
              grep -o '\"max_abs_error\": [^,]*' <<<\"$out\" | awk '{ if (!($2 >= 0 && $2 <= 1e-4)) { print \"error \" $2; exit 1 } }';
              text=$('$<TARGET_FILE:ffl_cli>' bench --config draws100 --vertices 6400 --repetitions 1 --rounds 1 --out '${CMAKE_BINARY_DIR}/bench_draws');
              grep -Eq 'prepare\\(\\) after a material change <= 200 ns: +[0-9]+ ns' <<<\"$text\";
              grep -q 'draws100: exact >= 8x OSMesa VBO draws' <<<\"$text\";
              grep -Eq \"draws100: glsl-vertex's first frame took [0-9.]+ ms .*, compiling 1 program;\" <<<\"$text\";
              grep -Eq \"draws100: glsl-vertex-uber's first frame took [0-9.]+ ms .*, compiling 1 program;\" <<<\"$text\";
              grep -q \"first frames: Mesa's shader cache off\" <<<\"$text\"")
    # --config picks configurations by name, spot8-frac among them (10 rows, a panel of its own);
    # a name it does not know is bad usage.
    add_test(NAME cli.bench_config COMMAND bash -c
             "set -e; out=$('$<TARGET_FILE:ffl_cli>' bench --json --config spot8-frac --vertices 4096 --repetitions 1 --rounds 1 --out '${CMAKE_BINARY_DIR}/bench_config');
              test $(grep -c '\"config\": \"spot8-frac\"' <<<\"$out\") -eq 10;
              test $(grep -c '\"config\": ' <<<\"$out\") -eq 10;
              test $(grep -c '>spot8-frac</text>' '${CMAKE_BINARY_DIR}/bench_config/bench.svg') -eq 1;
              ! grep -Eq 'nan|inf|\"max_abs_error\": -' <<<\"$out\";
              set +e; '$<TARGET_FILE:ffl_cli>' bench --config spot8,bogus >/dev/null 2>&1; test $? -eq 2")
    # docs/STABILITY.md is generated; it must match the program (Release builds: sanitizer builds
    # may round differently in the last bits).
    if(CMAKE_BUILD_TYPE STREQUAL "Release")
      add_test(NAME stability.table_matches_docs COMMAND bash -c
               "diff <('$<TARGET_FILE:ffl_cli>' stability --markdown) '${CMAKE_CURRENT_SOURCE_DIR}/docs/STABILITY.md'")
    endif()
    if(FFL_BUILD_SAMPLES)
      # The report page in headless Chromium: it loads and every image on it decodes.
      add_test(NAME report.chromium COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compat_tests/report/check_report.sh
               ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
      # Each sample built both ways draws the same picture (per-vertex paths within 1/255).
      add_test(NAME samples.both_builds_agree COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compat_tests/report/check_samples.sh
               ${CMAKE_BINARY_DIR})
    endif()
    if(TARGET ffl_image_diff AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
      # The browser: the WebAssembly module (./run web builds it before ./run test runs these)
      # under node, and each scene's page in headless Chromium (ANGLE on SwiftShader). Not in
      # sanitizer builds either: those build no WebAssembly module.
      find_program(FFL_NODE node)
      find_program(FFL_CHROMIUM chromium)
      if(FFL_NODE AND FFL_CHROMIUM)
        file(GLOB FFL_WEB_SCENES ${CMAKE_CURRENT_SOURCE_DIR}/samples/scripts/*.glc)
        add_test(NAME web.wasm_reference COMMAND ${FFL_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/compat_tests/web/check_wasm.js
                 ${FFL_WEB_BUILD_DIR}/ffl_web.js $<TARGET_FILE:ffl_cli> ${FFL_WEB_SCENES})
        add_test(NAME web.chromium COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compat_tests/web/check_webgl.sh
                 ${CMAKE_BINARY_DIR} ${FFL_WEB_BUILD_DIR}/ffl_web.js ${CMAKE_BINARY_DIR}/web)
        set_tests_properties(web.chromium PROPERTIES TIMEOUT 2400 DEPENDS glut.corpus)
        add_test(NAME web.viewer COMMAND bash -c "set -e; '$<TARGET_FILE:ffl_cli>' webgl '${CMAKE_CURRENT_SOURCE_DIR}/samples/scripts/two_sided_torus.glc' \
                 --viewer --width 200 --height 200 --module '${FFL_WEB_BUILD_DIR}/ffl_web.js' --out '${CMAKE_BINARY_DIR}/web/viewer'
                 '${FFL_NODE}' '${CMAKE_CURRENT_SOURCE_DIR}/compat_tests/web/check_viewer.js' '${CMAKE_BINARY_DIR}/web/viewer'")
      endif()
      # Every GLUT program in a real freeglut window on Xvfb against ffl's build and ffl's replay
      # of its apitrace dump, pixel for pixel. Not in sanitizer builds: their runtime must come
      # first in the process, before the frame grabber and apitrace that this test preloads.
      add_test(NAME glut.corpus COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compat_tests/glut/check_glut_corpus.sh
               ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/glut/corpus)
      if(TARGET ffl_gl)
        # The live libGL preloaded into every GLUT program's unmodified freeglut build.
        add_test(NAME live.corpus COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compat_tests/glut/check_live.sh
                 ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/live/corpus)
        # Each program's apitrace trace replayed by glretrace plain and with libffl_gl preloaded.
        add_test(NAME live.traces COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compat_tests/glut/check_traces.sh
                 ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/live/traces)
      endif()
    endif()
    if(TARGET ffl_gl AND TARGET ffl_image_diff AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
      # One legacy program built against OSMesa and against libffl_gl in an EGL core profile. Not in
      # sanitizer builds: libffl_gl's dlsym passes RTLD_NEXT lookups on by a sibling call, which
      # their optimisation level does not make.
      add_executable(ffl_live_core_osmesa compat_tests/live/core_profile.c)
      target_compile_definitions(ffl_live_core_osmesa PRIVATE FFL_LIVE_OSMESA)
      target_link_libraries(ffl_live_core_osmesa PRIVATE PkgConfig::OSMESA PNG::PNG m)
      add_executable(ffl_live_core_ffl compat_tests/live/core_profile.c)
      target_link_libraries(ffl_live_core_ffl PRIVATE ffl_gl PkgConfig::EGL PNG::PNG Threads::Threads m)
      add_test(NAME live.core_profile COMMAND bash -c "set -e; d='${CMAKE_BINARY_DIR}/live'; mkdir -p \"$d\"
               '$<TARGET_FILE:ffl_live_core_osmesa>' \"$d/core.osmesa.png\"
               FFL_LOG=1 '$<TARGET_FILE:ffl_live_core_ffl>' \"$d/core.ffl.png\" 4 2>\"$d/core.log\" || { cat \"$d/core.log\"; exit 1; }
               cat \"$d/core.log\"; grep -q ' 0 left to the driver' \"$d/core.log\"
               '$<TARGET_FILE:ffl_image_diff>' \"$d/core.osmesa.png\" \"$d/core.ffl.png\" --heatmap \"$d/core.diff.png\"
               FFL_LIGHTING=cpu '$<TARGET_FILE:ffl_live_core_ffl>' \"$d/core.cpu.png\" 2>\"$d/core.cpu.log\" || { cat \"$d/core.cpu.log\"; exit 1; }
               '$<TARGET_FILE:ffl_image_diff>' \"$d/core.osmesa.png\" \"$d/core.cpu.png\"")
    endif()
    if(TARGET ffl_shape_check)
      # Every GLU quadric and freeglut shape, vertex for vertex against libGLU's and freeglut's calls.
      # Sanitizer builds check the quadrics alone: freeglut's window and X's connection live until
      # exit, which LeakSanitizer would report as leaks of code that is not ffl's.
      if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
        add_test(NAME glut.shapes COMMAND $<TARGET_FILE:ffl_shape_check> --glu-only)
      else()
        add_test(NAME glut.shapes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compat_tests/glut/check_shapes.sh ${CMAKE_BINARY_DIR})
      endif()
    endif()
  endif()
endif()

# ---------------------------------------------------------------- fuzzers (clang: -DFFL_BUILD_FUZZERS=ON)
option(FFL_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
if(FFL_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FFL_BUILD_FUZZERS needs clang (CXX=clang++-14)")
  endif()
  target_compile_options(ffl PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  foreach(target fuzz_script fuzz_context fuzz_glsl fuzz_capi)
    add_executable(${target} compat_tests/fuzz/${target}.cpp)
    target_link_libraries(${target} PRIVATE ffl)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()

# ---------------------------------------------------------------- install: find_package(ffl), pkg-config, .deb
# find_package(ffl) gives ffl::ffl; ffl::draw too where OSMesa, EGL and libpng are found
# (find_package(ffl REQUIRED COMPONENTS draw) insists on it).
include(CMakePackageConfigHelpers)
set(FFL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ffl)
install(TARGETS ffl EXPORT fflTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT fflTargets NAMESPACE ffl:: DESTINATION ${FFL_CMAKE_DIR})
install(DIRECTORY include/ffl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        PATTERN gl_draw.h EXCLUDE PATTERN glut.h EXCLUDE PATTERN compat EXCLUDE)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/ffl/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ffl)
set(FFL_PC_FILES ffl)
if(FFL_BUILD_DRAW)
  install(TARGETS ffl_render ffl_draw EXPORT fflDrawTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT fflDrawTargets NAMESPACE ffl:: DESTINATION ${FFL_CMAKE_DIR})
  install(FILES include/ffl/gl_draw.h include/ffl/glut.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ffl)
  install(DIRECTORY include/ffl/compat DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ffl)
  list(APPEND FFL_PC_FILES ffl_draw)
endif()
if(FFL_BUILD_TOOLS)
  install(TARGETS ffl_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # The WebAssembly module for `ffl webgl`, where the installed ffl looks (../share/ffl), when
  # ./run web has built it.
  install(FILES ${FFL_WEB_BUILD_DIR}/ffl_web.js DESTINATION ${CMAKE_INSTALL_DATADIR}/ffl OPTIONAL)
endif()
configure_package_config_file(cmake/fflConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/fflConfig.cmake
  INSTALL_DESTINATION ${FFL_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fflConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fflConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/fflConfigVersion.cmake
  DESTINATION ${FFL_CMAKE_DIR})
# The .pc files name the prefix installed to (cmake --install --prefix, or the package's /usr),
# so they are written at install time rather than at configure time.
foreach(pc ${FFL_PC_FILES})
  install(CODE "
    set(PROJECT_VERSION \"${PROJECT_VERSION}\")
    set(CMAKE_INSTALL_LIBDIR \"${CMAKE_INSTALL_LIBDIR}\")
    set(CMAKE_INSTALL_INCLUDEDIR \"${CMAKE_INSTALL_INCLUDEDIR}\")
    configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/cmake/${pc}.pc.in\" \"${CMAKE_CURRENT_BINARY_DIR}/pkgconfig/${pc}.pc\" @ONLY)")
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pkgconfig/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()

# cpack -G DEB --config build/CPackConfig.cmake: one package with the libraries, headers, CMake
# and pkg-config files and the ffl command. Its shared-library Depends come from dpkg-shlibdeps.
set(CPACK_PACKAGE_NAME ffl)
set(CPACK_PACKAGE_VENDOR "ffl developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "OpenGL fixed-function lighting as a C++ library, checked against Mesa")
set(CPACK_PACKAGE_CONTACT "ffl developers <ffl@localhost>")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The headers include GLM's; ffl::draw's consumers link OSMesa, EGL and libpng themselves.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libglm-dev")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libosmesa6-dev, libegl-dev, libpng-dev, libegl-mesa0, libgl1-mesa-dri, pkg-config")
set(CPACK_PACKAGE_FILE_NAME_DEFAULT ON)
include(CPack)
