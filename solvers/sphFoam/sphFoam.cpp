// sphFoam: the WCSPH solver. Usage: sphFoam [-case DIR]
#include "Simulation.h"
#include "core/InputError.h"
#include "io/Banner.h"

#include <cstring>
#include <iostream>

int main(int argc, char** argv) {
    std::filesystem::path caseDir = ".";
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "-case") && i + 1 < argc) {
            caseDir = argv[++i];
        } else if (!std::strcmp(argv[i], "-help") || !std::strcmp(argv[i], "--help")) {
            std::cout << "Usage: sphFoam [-case DIR]\n  Runs the WCSPH solver on the case directory DIR "
                         "(default: the current directory), from the time folder chosen by startFrom.\n";
            return 0;
        } else {
            std::cerr << "sphFoam: unknown argument '" << argv[i] << "' (usage: sphFoam [-case DIR])\n";
            return 1;
        }
    }
    try {
        // Everything is read and validated before anything is written.
        const sph::CaseSettings settings = sph::readCase(caseDir, /*withControl*/ true, /*withPreProcess*/ false);
        sph::printBanner(std::cout, "sphFoam", caseDir);
        return sph::runSimulation(settings);
    } catch (const sph::InputError& e) {
        std::cerr << "sphFoam: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "sphFoam: " << e.what() << "\n";
        return 1;
    }
}
