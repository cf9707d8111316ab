# The read-only data every program finds beside itself (runtime/installed_paths.h), listed once:
# staged here into the build tree's share/roadcast at configure time (an edit of one of these files
# re-runs it), and installed by deploy/CMakeLists.txt from the same lists.
file(GLOB ROADCAST_DATA_PROFILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/deploy/dds/*.xml)
file(GLOB ROADCAST_DATA_MODELS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/deploy/models/*.rcmodel)
set(ROADCAST_DATA_YARDSTICK ${PROJECT_SOURCE_DIR}/tools/train/pytorch_yardstick.py)
foreach(kind dds:PROFILES models:MODELS train:YARDSTICK)
  string(REPLACE ":" ";" kind ${kind})
  list(GET kind 0 sub)
  list(GET kind 1 list)
  foreach(f ${ROADCAST_DATA_${list}})
    cmake_path(GET f FILENAME name)
    configure_file(${f} ${ROADCAST_BUILD_DATADIR}/${sub}/${name} COPYONLY)
  endforeach()
endforeach()
