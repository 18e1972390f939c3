# The rogue participant writes raw samples of the generated types.
target_link_libraries(test_dds PRIVATE forage_msgs CycloneDDS::ddsc)
