add_subdirectory(meniscus)
