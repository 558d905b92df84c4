# Output layer: HDF5/XDMF snapshots, probe CSV, run.json, terminal progress.
add_library(floesph_io STATIC AtomicFile.cpp SnapshotWriter.cpp SnapshotReader.cpp ProbeWriter.cpp RunReport.cpp Progress.cpp)
# HDF5 stays private: no public header includes hdf5.h, so users of the output layer do not
# inherit its include paths or definitions.
target_link_libraries(floesph_io PUBLIC floesph_core PRIVATE HDF5::HDF5 floesph_warnings)
