# mmc_vision: not built yet (see the open issues).
