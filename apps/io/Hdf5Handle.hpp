#pragma once
/// \file Hdf5Handle.hpp
/// An owned HDF5 identifier, shared by the snapshot writer and reader.

#include "core/Error.hpp"

#include <hdf5.h>

#include <string>

namespace floe::io {

/// HDF5 prints its own error stack on every failed call; the reader and the writer report
/// failures themselves, so the printing is off while they work and restored afterwards.
class QuietHdf5 {
  public:
    QuietHdf5() {
        H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
    ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
    QuietHdf5(const QuietHdf5&) = delete;
    QuietHdf5& operator=(const QuietHdf5&) = delete;

  private:
    H5E_auto2_t func_ = nullptr;
    void* data_ = nullptr;
};

/// The operating system's reason for the HDF5 failure just reported, as " (reason)", or "".
/// HDF5's POSIX file driver records it in the error stack as "... error message = 'No space
/// left on device' ..."; errno itself is not reliable after the library's clean-up calls. Read
/// at once: the next HDF5 call (a close during unwinding) clears the stack.
inline std::string hdf5SystemReason() {
    std::string reason;
    auto visit = [](unsigned, const H5E_error2_t* e, void* out) -> herr_t {
        std::string& r = *static_cast<std::string*>(out);
        if (!r.empty() || !e->desc) return 0;
        const std::string d = e->desc;
        const std::string key = "error message = '";
        const auto at = d.find(key);
        if (at == std::string::npos) return 0;
        const auto end = d.find('\'', at + key.size());
        if (end != std::string::npos) r = d.substr(at + key.size(), end - at - key.size());
        return 0;
    };
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, visit, &reason);
    return reason.empty() ? reason : " (" + reason + ")";
}

/// Owns one HDF5 identifier; closing in the destructor means an exception thrown half-way
/// through a snapshot still releases the file (so a temporary can be removed, or a bad input
/// file is not left open).
class Hdf5Handle {
  public:
    using Closer = herr_t (*)(hid_t);
    /// Throws InputError "snapshot: HDF5 could not <verb> <what>" when `id` is invalid.
    Hdf5Handle(hid_t id, Closer closer, const std::string& what, const char* verb = "create")
        : id_(id), closer_(closer) {
        if (id_ < 0)
            throw InputError("snapshot: HDF5 could not " + std::string(verb) + " " + what +
                             hdf5SystemReason());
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
        if (status < 0)
            throw InputError("snapshot: HDF5 could not close " + what + hdf5SystemReason());
    }

  private:
    hid_t id_;
    Closer closer_;
};

} // namespace floe::io
