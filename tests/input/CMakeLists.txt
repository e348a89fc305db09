meniscus_add_test(NAME test_input
  SOURCES test_parse_deck.cpp test_bad_decks.cpp test_material_tables.cpp test_deck_docs.cpp test_sanity_checks.cpp
  LIBS meniscus_input
  LABELS input)
# The same decks against the meshes they name (gmsh meshes the .geo files).
meniscus_add_test(NAME test_input_mesh SOURCES test_deck_with_mesh.cpp LIBS meniscus_input meniscus_mesh
  LABELS input)
# Not a test: regenerates the reference part of docs/deck.md from the schema (test_input checks it is current).
add_executable(update_deck_docs update_deck_docs.cpp)
target_link_libraries(update_deck_docs PRIVATE meniscus_input meniscus_warnings)
