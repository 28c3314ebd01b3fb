// Compiled into every program built against an installed loci (lociConfig.cmake adds it to
// loci::engine's interface sources): names that prefix's data root for engine/base/data_files.h,
// which a statically linked program cannot find from its own location. Weak, so that a
// program and a library of its own that both link loci may each carry a copy.
extern "C" __attribute__((weak)) const char* loci_installed_data_dir() { return LOCI_INSTALLED_DATA_DIR; }
