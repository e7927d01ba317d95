# hallway::run — the engine over a sequence on disk (RunEngine) and the run
# scored against the sequence's truth (EvaluateRun): `hallway run`, `eval`,
# `demo`, `bench engine`; and the engine fed a drive's frames in memory
# (EngineScorer): the sweep's engine stage. A tool: it may read
# the test bed's sequence format and truth (sim); the engine itself never does.
hallway_module(run ${CMAKE_CURRENT_SOURCE_DIR}
  LIBS hallway::sim hallway::engine
  TEST_LIBS hallway::testing)
