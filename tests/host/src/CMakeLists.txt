# tests/host/src — what the host parts share (host/src).
attsim_add_test(host_status_message_test status_message_test.cpp)
