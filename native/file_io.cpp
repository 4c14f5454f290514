#include "file_io.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lnslab::native {

Result<std::string> read_text_file(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return Status::error("cannot read '" + path + "': it is a directory");
    errno = 0;
    std::ifstream in(path, std::ios::binary);
    if (!in) return Status::error("cannot read '" + path + "': " + std::strerror(errno ? errno : ENOENT));
    std::ostringstream contents;
    contents << in.rdbuf();
    if (in.bad()) return Status::error("cannot read '" + path + "': read error");
    return contents.str();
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
