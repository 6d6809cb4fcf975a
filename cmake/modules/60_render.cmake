# Offscreen renderer (OSMesa software GL, FreeType text, libpng output) and the dtpp_render tool.
# Only libOSMesa is linked for GL: it exports the gl* entry points itself, and mixing it with
# libGL (GLX dispatch) would route calls away from the OSMesa context.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)

# Two libraries: dtpp_scene, the scene description (grid scenes, robot markers, camera, traces;
# Eigen and JSON only), which the ROS marker nodes and planner_node use; dtpp_render, the pixels
# (OSMesa, FreeType, libpng), which only the renderer tool and snapshot_node link.
set(DTPP_RENDER_GL_SOURCES contact_sheet gl_primitives image marker_drawer offscreen_renderer overlay
                           render_job text_rasterizer)
file(GLOB dtpp_scene_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/render/*.cpp)
set(dtpp_render_sources)
foreach(name ${DTPP_RENDER_GL_SOURCES})
  list(REMOVE_ITEM dtpp_scene_sources ${PROJECT_SOURCE_DIR}/src/render/${name}.cpp)
  list(APPEND dtpp_render_sources ${PROJECT_SOURCE_DIR}/src/render/${name}.cpp)
endforeach()
add_library(dtpp_scene STATIC ${dtpp_scene_sources})
target_include_directories(dtpp_scene PUBLIC
                           $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(dtpp_scene PUBLIC dtpp_model dtpp_loop nlohmann_json::nlohmann_json Eigen3::Eigen)
add_library(dtpp_render STATIC ${dtpp_render_sources})
target_link_libraries(dtpp_render PUBLIC dtpp_scene PkgConfig::OSMESA Freetype::Freetype PNG::PNG)
# The library already owns the target name dtpp_render; the executable keeps it as file name.
dtpp_tool(NAME dtpp_render_tool SOURCE src/tools/dtpp_render_main.cpp
          LIBS dtpp_render CLI11::CLI11)
set_target_properties(dtpp_render_tool PROPERTIES OUTPUT_NAME dtpp_render)
dtpp_gtests(DIR test/render LIBS dtpp_render)
if(CATKIN_ENABLE_TESTING AND TARGET dtpp_render_cli_test)
  # The CLI test runs the real executable.
  add_dependencies(dtpp_render_cli_test dtpp_render_tool)
  target_compile_definitions(dtpp_render_cli_test PRIVATE
                             DTPP_RENDER_EXE="$<TARGET_FILE:dtpp_render_tool>")
endif()
dtpp_bench(NAME bench_render SOURCE bench/render_bench.cpp LIBS dtpp_render)
if(TARGET bench_render)
  target_compile_definitions(bench_render PRIVATE DTPP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
