# What people look at: a trace drawn as SVG (porca render), the animated replay page (porca
# replay) and the summary's charts (porca plot).
add_library(porca_viz STATIC plot.cpp render.cpp replay.cpp video.cpp)
target_include_directories(porca_viz PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/porca> PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(porca_viz PUBLIC porca_sim PRIVATE porca_flags)

# The replay page (replay_page.html) compiled in as one raw string literal, so that `porca
# replay` needs no file beside the binary.
set(REPLAY_PAGE ${CMAKE_CURRENT_SOURCE_DIR}/replay_page.html)
set(REPLAY_PAGE_INC ${CMAKE_CURRENT_BINARY_DIR}/replay_page.inc)
add_custom_command(OUTPUT ${REPLAY_PAGE_INC}
  COMMAND ${CMAKE_COMMAND} -DIN=${REPLAY_PAGE} -DOUT=${REPLAY_PAGE_INC} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  DEPENDS ${REPLAY_PAGE} ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  COMMENT "Embedding the replay page")
target_sources(porca_viz PRIVATE ${REPLAY_PAGE_INC})
