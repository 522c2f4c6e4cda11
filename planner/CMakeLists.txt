# mmc_planner: not built yet (see the open issues).
