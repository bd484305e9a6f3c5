# tests/host/src — what the host parts share (host/src).
attsim_add_test(host_status_message_test status_message_test.cpp)
attsim_add_test(host_utc_epoch_test utc_epoch_test.cpp)
attsim_add_test(host_wgs84_test wgs84_test.cpp)
