#pragma once
/// \file Hdf5Handle.hpp
/// An owned HDF5 identifier, shared by the snapshot writer and reader.

#include "core/Error.hpp"

#include <hdf5.h>

#include <string>

namespace floe::io {

/// Owns one HDF5 identifier; closing in the destructor means an exception thrown half-way
/// through a snapshot still releases the file (so a temporary can be removed, or a bad input
/// file is not left open).
class Hdf5Handle {
  public:
    using Closer = herr_t (*)(hid_t);
    /// Throws InputError "snapshot: HDF5 could not <verb> <what>" when `id` is invalid.
    Hdf5Handle(hid_t id, Closer closer, const std::string& what, const char* verb = "create")
        : id_(id), closer_(closer) {
        if (id_ < 0) throw InputError("snapshot: HDF5 could not " + std::string(verb) + " " + what);
    }
    Hdf5Handle(const Hdf5Handle&) = delete;
    Hdf5Handle& operator=(const Hdf5Handle&) = delete;
    ~Hdf5Handle() {
        if (id_ >= 0) closer_(id_);
    }
    hid_t get() const { return id_; }
    /// Close now and report failure (the destructor cannot): for files this is where buffered
    /// data reach the disk.
    void close(const std::string& what) {
        const herr_t status = closer_(id_);
        id_ = -1;
        if (status < 0) throw InputError("snapshot: HDF5 could not close " + what);
    }

  private:
    hid_t id_;
    Closer closer_;
};

} // namespace floe::io
