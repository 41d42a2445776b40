// Reading a whole file with a size limit, refusing what is not a regular file (a directory, a device,
// a FIFO: opened non-blocking, so a FIFO without a writer does not hang). Plain C++ and POSIX; each
// reader throws its own error kind from the result (the model's tables, the batch's case files).
#pragma once
#include <cstddef>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rotorsim {

struct BoundedRead {
    bool opened = false; ///< false: open() failed (text and why empty)
    std::string text;    ///< the file's bytes, when why is empty
    std::string why;     ///< the reason it was refused, "" when read
};

/// \p what names the file's kind in the reasons ("table file"); \p statFailure is the reason given
/// when the opened file cannot be examined.
inline BoundedRead readBoundedRegularFile(const std::string& path, size_t maxBytes, const std::string& what,
                                          const std::string& statFailure) {
    BoundedRead r;
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return r;
    r.opened = true;
    struct stat st {};
    if (::fstat(fd, &st) != 0) r.why = statFailure;
    else if (S_ISDIR(st.st_mode)) r.why = "is a directory, not a " + what;
    else if (!S_ISREG(st.st_mode)) r.why = "is not a regular file (a device or a FIFO): a " + what + " must be a file";
    else if (static_cast<unsigned long long>(st.st_size) > maxBytes)
        r.why = "the " + what + " has " + std::to_string(st.st_size) + " bytes, more than the limit of " + std::to_string(maxBytes);
    else {
        r.text.resize(static_cast<size_t>(st.st_size));
        size_t got = 0;
        while (got < r.text.size()) {
            const ssize_t n = ::read(fd, &r.text[got], r.text.size() - got);
            if (n <= 0) break;
            got += static_cast<size_t>(n);
        }
        r.text.resize(got); // a file that shrank while read: what was there
    }
    ::close(fd);
    return r;
}

} // namespace rotorsim
