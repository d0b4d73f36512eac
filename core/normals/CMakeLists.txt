target_sources(texsketch_core PRIVATE
    NormalField.h
    NormalEnergy.h NormalEnergy.cpp
    NormalSystem.h NormalSystem.cpp
    NormalSolver.h NormalSolver.cpp NormalSolverSetup.cpp NormalSolverGalerkin.cpp
    detail/NormalSolverImpl.h detail/CsrKernels.h detail/FineLevel.h detail/Prolongation.h detail/Galerkin.h
    RegionConstraints.h RegionConstraints.cpp)
