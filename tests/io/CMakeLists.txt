find_package(ZLIB REQUIRED)
neuroaction_test(io_test SOURCES file_test.cc json_reader_test.cc write_file_test.cc LIBS neuroaction_io ZLIB::ZLIB)
