// sphPostProcess (first form, a placeholder): checks its arguments and the function name
// against the case's controlDict functions. The post-processing itself comes later; the
// solver's runtime output of each function is already in postProcessing/<name>/.
// Usage: sphPostProcess [-case DIR] -func NAME [-time RANGE] [-plot]
#include "io/CaseDictionaries.h"

#include <cstring>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
    const char* usage = "Usage: sphPostProcess [-case DIR] -func NAME [-time RANGE] [-plot]\n";
    std::string caseDir = ".", func;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if ((a == "-case" || a == "-func" || a == "-time") && i + 1 < argc) {
            if (a == "-case") caseDir = argv[++i];
            else if (a == "-func") func = argv[++i];
            else ++i;
        } else if (a == "-plot") {
        } else if (a == "-help" || a == "--help") {
            std::cout << usage;
            return 0;
        } else {
            std::cerr << "sphPostProcess: unknown argument '" << a << "'\n" << usage;
            return 1;
        }
    }
    if (func.empty()) {
        std::cerr << "sphPostProcess: no -func given\n" << usage;
        return 1;
    }
    try {
        const sph::CaseSettings cs = sph::readCase(caseDir, /*withControl*/ true, /*withPreProcess*/ false);
        std::string known;
        for (const auto& f : cs.control.functions) {
            if (f.name == func) {
                std::cout << "sphPostProcess: function '" << func << "' (" << f.type
                          << "): nothing to do yet; sphFoam's output is in postProcessing/" << func
                          << "/\n";
                return 0;
            }
            known += (known.empty() ? "" : ", ") + f.name;
        }
        std::cerr << "sphPostProcess: unknown function '" << func << "' (controlDict functions: "
                  << (known.empty() ? "none" : known) << ")\n";
    } catch (const std::exception& e) {
        std::cerr << "sphPostProcess: " << e.what() << "\n";
    }
    return 1;
}
