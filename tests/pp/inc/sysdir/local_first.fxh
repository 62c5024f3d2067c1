float sysdir_loses;
