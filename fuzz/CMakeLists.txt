# libFuzzer target on the deck reader (fuzz_reader.cpp); run with scripts/fuzz.sh. Needs clang.
# The reader and what the compile step calls (model, element shapes, materials, rigid bodies,
# contact surfaces) are built a second time here, instrumented for libFuzzer, ASan and UBSan;
# the solver, output, builders and studies are not needed.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MYODYN_BUILD_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

file(GLOB MYODYN_READER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/src/io/*.cpp ${CMAKE_SOURCE_DIR}/src/core/*.cpp ${CMAKE_SOURCE_DIR}/src/material/*.cpp
  ${CMAKE_SOURCE_DIR}/src/rigid/*.cpp ${CMAKE_SOURCE_DIR}/src/contact/*.cpp)
list(APPEND MYODYN_READER_SOURCES ${CMAKE_SOURCE_DIR}/src/element/hex8.cpp)  # shape check of hexahedra
set(MYODYN_FUZZ_FLAGS -O1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)

add_library(myodyn_reader_fuzz STATIC ${MYODYN_READER_SOURCES})
target_include_directories(myodyn_reader_fuzz PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(myodyn_reader_fuzz PRIVATE -fsanitize=fuzzer-no-link ${MYODYN_FUZZ_FLAGS})
target_compile_definitions(myodyn_reader_fuzz PUBLIC MYODYN_VERSION="${PROJECT_VERSION}"
                           MYODYN_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
target_link_libraries(myodyn_reader_fuzz PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json
                      OpenMP::OpenMP_CXX)

add_executable(fuzz_reader fuzz_reader.cpp)
target_compile_options(fuzz_reader PRIVATE -fsanitize=fuzzer ${MYODYN_FUZZ_FLAGS})
target_link_options(fuzz_reader PRIVATE -fsanitize=fuzzer ${MYODYN_FUZZ_FLAGS})
target_link_libraries(fuzz_reader PRIVATE myodyn_reader_fuzz)
