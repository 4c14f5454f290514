#include "file_io.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <cstdio>
#include <fstream>

namespace lnslab::native {

Result<std::string> read_text_file(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return Status::error("cannot read '" + path + "': it is a directory");
    errno = 0;
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (file == nullptr) return Status::error("cannot read '" + path + "': " + std::strerror(errno ? errno : ENOENT));
    std::string contents;
    char buffer[1 << 16];
    int error = 0;
    for (;;) {
        errno = 0;
        const std::size_t got = std::fread(buffer, 1, sizeof buffer, file);
        contents.append(buffer, got);
        if (got == sizeof buffer) continue;
        // A read that fails part-way (an I/O error, /proc/self/mem) is reported as such.
        if (std::ferror(file) != 0) error = errno != 0 ? errno : EIO;
        break;
    }
    std::fclose(file);
    if (error != 0) return Status::error("cannot read '" + path + "': " + std::strerror(error));
    return contents;
}

Status write_text_file(const std::string& path, std::string_view contents) {
    errno = 0;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) return Status::error("cannot write '" + path + "': " + std::strerror(errno ? errno : EACCES));
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) return Status::error("cannot write '" + path + "': write error");
    return Status::ok();
}

}  // namespace lnslab::native
