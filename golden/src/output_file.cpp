#include "polardot/output_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>

namespace polardot {

std::string temporary_name_for(const std::string& path) {
    const auto slash = path.rfind('/');
    const std::string dir = slash == std::string::npos ? std::string{} : path.substr(0, slash + 1);
    const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    return dir + "." + base + ".tmp" + std::to_string(::getpid());
}

void rename_into_place(const std::string& temp, const std::string& path) {
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        std::remove(temp.c_str());
        throw std::runtime_error("cannot write " + path + ": " + why);
    }
}

OutputFile::OutputFile(const std::string& path) : path_(path) {
    if (is_stdout()) return;
    temp_path_ = temporary_name_for(path);
    file_.open(temp_path_, std::ios::out | std::ios::trunc | std::ios::binary);
    if (!file_) {
        throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    }
}

OutputFile::~OutputFile() {
    if (!is_stdout() && !committed_) {
        file_.close();
        std::remove(temp_path_.c_str());
    }
}

std::ostream& OutputFile::stream() {
    return is_stdout() ? std::cout : file_;
}

void OutputFile::commit() {
    if (is_stdout()) {
        std::cout.flush();
        if (!std::cout) throw std::runtime_error("cannot write to standard output");
        committed_ = true;
        return;
    }
    file_.flush();
    file_.close();
    if (!file_) throw std::runtime_error("cannot write " + path_);
    rename_into_place(temp_path_, path_);
    committed_ = true;
}

}  // namespace polardot
