# One static library per area; each area's CMakeLists.txt lists its sources explicitly.
# Order matters only for readability: targets may be referenced before they are defined.
set(MENISCUS_AREAS core mesh parallel element material model thermal mechanics contact time io input verification implicit solver)
foreach(area IN LISTS MENISCUS_AREAS)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt")
    add_subdirectory(${area})
  endif()
endforeach()

add_library(meniscus INTERFACE)
add_library(meniscus::meniscus ALIAS meniscus)
foreach(area IN LISTS MENISCUS_AREAS)
  if(TARGET meniscus_${area})
    target_link_libraries(meniscus INTERFACE meniscus_${area})
  endif()
endforeach()
