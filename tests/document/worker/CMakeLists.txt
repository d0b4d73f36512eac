texsketch_add_test(texsketch_worker_tests SOURCES DocumentPipelineTest.cpp PreviewTest.cpp WorkerStressTest.cpp RegionLocatorTest.cpp LIBS texsketch_document Qt6::Test QT)
