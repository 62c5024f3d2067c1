float from_sysdir;
