# What every layer uses and that knows nothing of the model.
file(GLOB LOOPSCOPE_BASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(loopscope_base STATIC ${LOOPSCOPE_BASE_SOURCES})
target_include_directories(loopscope_base PUBLIC ${PROJECT_SOURCE_DIR})
# zlib: AtomicFile's gzip mode (traces written as .jsonl.gz).
find_package(ZLIB REQUIRED)
target_link_libraries(loopscope_base PRIVATE loopscope_options ZLIB::ZLIB)
target_compile_definitions(loopscope_base PUBLIC LOOPSCOPE_VERSION="${PROJECT_VERSION}")
