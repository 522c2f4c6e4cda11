# mmc_coil_driver: not built yet (see the open issues).
