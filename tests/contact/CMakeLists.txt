foreach(t gap_conductance contact_deck mold_placement)
  meniscus_add_test(NAME test_contact_${t} SOURCES test_${t}.cpp LIBS meniscus_contact meniscus_input LABELS contact)
endforeach()
foreach(t block billet prescribed_heat implicit_contact)
  meniscus_add_test(NAME test_contact_${t} SOURCES test_${t}.cpp LIBS meniscus_contact meniscus_solver meniscus_input
                    LABELS contact)
  target_include_directories(test_contact_${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endforeach()
