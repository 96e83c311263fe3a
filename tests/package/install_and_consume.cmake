# Installs the build tree into a fresh prefix, then configures, builds and runs
# an out-of-tree consumer that only uses find_package(d3dx_compat CONFIG REQUIRED).
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()
set(cfg)
if(CONFIG)
  set(cfg --config ${CONFIG})
endif()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} ${cfg})
run(${CMAKE_COMMAND} -S ${CONSUMER_SRC} -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer)
# The framework program: two frames written as PNGs; skipped only where the
# machine gives no GL device (the message then names CreateDevice), or where
# the package has no framework (a build without the GL device).
if(NOT EXISTS ${WORK_DIR}/build/framework_consumer)
  if(EXPECT_FRAMEWORK)
    message(FATAL_ERROR "the build has dx8_framework but the installed package does not export it")
  endif()
  message(STATUS "the package has no dx8_framework: framework consumer skipped")
  return()
endif()
# On both backends (--backend is the framework's flag); EGL is skipped with
# the reason where it gives no context (as the in-tree EGL tests do).
foreach(backend osmesa egl)
  set(frames ${WORK_DIR}/frames_${backend})
  execute_process(COMMAND ${WORK_DIR}/build/framework_consumer --frames 2 --size 48x16 --out-dir ${frames}
                          --backend ${backend} ${CONSUMER_SRC}/quad.x
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    if(err MATCHES "CreateDevice failed")
      message(STATUS "no GL device here (${backend}): framework consumer run skipped (${err})")
    else()
      message(FATAL_ERROR "framework_consumer --backend ${backend} failed (${rc}):\n${out}\n${err}")
    endif()
  else()
    foreach(f frame_0000.png frame_0001.png)
      if(NOT EXISTS ${frames}/${f})
        message(FATAL_ERROR "framework_consumer --backend ${backend} wrote no ${f}:\n${out}")
      endif()
    endforeach()
    if(EXISTS ${frames}/frame_0002.png)
      message(FATAL_ERROR "framework_consumer --backend ${backend} wrote a third frame")
    endif()
    message(STATUS "${backend}: ${out}")
  endif()
endforeach()

# sample/clip_mirror, an SDK-style sample of this repository, built on its own
# against the same install (its CMakeLists.txt is a consumer project when it
# is the top level) and run for two frames with its media.
if(SAMPLE_SRC)
  run(${CMAKE_COMMAND} -S ${SAMPLE_SRC} -B ${WORK_DIR}/clip_mirror -G ${GENERATOR}
      -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
  run(${CMAKE_COMMAND} --build ${WORK_DIR}/clip_mirror)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env D3DX_COMPAT_MEDIA_PATH=${SAMPLE_SRC}/media
                          ${WORK_DIR}/clip_mirror/clip_mirror --frames 2 --size 64x48 --out-dir ${WORK_DIR}/clip_frames
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    if(err MATCHES "CreateDevice failed")
      message(STATUS "no GL device here: clip_mirror run skipped (${err})")
    else()
      message(FATAL_ERROR "clip_mirror built against the install failed (${rc}):\n${out}\n${err}")
    endif()
  elseif(NOT EXISTS ${WORK_DIR}/clip_frames/frame_0001.png OR EXISTS ${WORK_DIR}/clip_frames/frame_0002.png)
    message(FATAL_ERROR "clip_mirror built against the install did not write exactly two frames:\n${out}")
  else()
    message(STATUS "${out}")
  endif()
endif()
