// ThreadSanitizer build only (NEUROACTION_TSAN puts tests/tsan/include ahead
// of the system headers): protobuf's map_field.h seen with the layout of
// Debian's libprotobuf.
//
// protobuf 3.21's map_field.h gives MapFieldBase two extra counters (seq1_,
// seq2_, its ConstAccess/MutableAccess race probe) when __SANITIZE_THREAD__
// is defined. Debian's libprotobuf.so is built without -fsanitize=thread, so
// there MapFieldBase is 8 bytes smaller: google.protobuf.Struct is 144 bytes
// to the library and 152 to a TSan translation unit, and every field behind
// a map sits at another offset on each side. The inline GetCachedSize() of
// ExperimentConfig.env_config (a Struct) then read the wrong word, and
// MessageToJsonString aborted with "CHECK failed: target + size == res"
// (message_lite.cc:352); an inline map insert into a Struct segfaults.
// Hiding the macro while map_field.h (and only it) is read keeps one layout
// on both sides. Nothing else changes: the code is still instrumented (that
// is the compiler flag, not the macro) and the rest of the headers (libstdc++,
// abseil, gRPC) still see __SANITIZE_THREAD__.
#pragma push_macro("__SANITIZE_THREAD__")
#undef __SANITIZE_THREAD__
#include_next <google/protobuf/map_field.h>
#pragma pop_macro("__SANITIZE_THREAD__")
