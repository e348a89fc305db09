foreach(t gap_conductance contact_deck)
  meniscus_add_test(NAME test_contact_${t} SOURCES test_${t}.cpp LIBS meniscus_contact meniscus_input LABELS contact)
endforeach()
foreach(t block billet)
  meniscus_add_test(NAME test_contact_${t} SOURCES test_${t}.cpp LIBS meniscus_contact meniscus_solver meniscus_input
                    LABELS contact)
  target_include_directories(test_contact_${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endforeach()
# Not a test: runs a billet case with the contact and writes CSV for benchmarks/billet/plot_billet.py.
add_executable(contact_billet_run billet_run.cpp)
target_link_libraries(contact_billet_run PRIVATE meniscus_contact meniscus_solver meniscus_input MPI::MPI_CXX
                      meniscus_warnings)
target_include_directories(contact_billet_run PRIVATE ${PROJECT_SOURCE_DIR}/tests)
