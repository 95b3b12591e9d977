neuroaction_test(status_macros_test SOURCES status_macros_test.cc LIBS neuroaction_status absl::strings)
