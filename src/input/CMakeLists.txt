add_library(meniscus_input STATIC
  deck_schema.cpp
  toml_reader.cpp
  deck_overrides.cpp
  parse_deck.cpp
  material_tables.cpp
  validate_deck_against_mesh.cpp
  describe_deck.cpp
  source_map.cpp
  sanity_checks.cpp
  mold_placement.cpp)
target_include_directories(meniscus_input PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(meniscus_input PUBLIC meniscus_core meniscus_material meniscus_mesh meniscus_contact
                      PRIVATE tomlplusplus::tomlplusplus fmt::fmt meniscus_warnings)
# meniscus_material: model = "steel" generates its tables with apply_steel_grade and resolve_steel_tables.
# meniscus_contact: the mold sections, to check against the mesh that a mold starts outside the strand.
