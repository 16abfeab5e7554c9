# Hostile and oversized set-up files (issue 14, section 5): errors and
# bounded memory, each read in a child with a capped address space.
navd_add_test(test_hostile_files LABEL unit SOURCES hostile_files_test.cpp LIBS navconfig navdrivers navio)
