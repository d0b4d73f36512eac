texsketch_add_test(texsketch_document_tests
    SOURCES DocumentTest.cpp CommandsTest.cpp UndoPropertyTest.cpp UndoBudgetTest.cpp EditFunctionsTest.cpp TestDocuments.h TestDocuments.cpp
    LIBS texsketch_document Qt6::Test QT)
