#include "io/Banner.h"

#include <ctime>
#include <unistd.h>

namespace sph {

std::string currentDateTime() {
    std::time_t t = std::time(nullptr);
    char buf[64];
    std::strftime(buf, sizeof buf, "%a %b %d %Y %H:%M:%S", std::localtime(&t));
    return buf;
}

void printBanner(std::ostream& os, const std::string& program, const std::filesystem::path& caseDir) {
    char host[256] = "unknown";
    gethostname(host, sizeof host - 1);
    os << "/*---------------------------------------------------------------------------*\\\n"
       << "  sphSuite: weakly-compressible SPH for free-surface flow     version 0.1.0\n"
       << "\\*---------------------------------------------------------------------------*/\n"
       << "Program : " << program << "\n"
       << "Case    : " << std::filesystem::absolute(caseDir).lexically_normal().string() << "\n"
       << "Date    : " << currentDateTime() << "\n"
       << "Host    : " << host << "\n"
       << "PID     : " << getpid() << "\n\n";
}

} // namespace sph
