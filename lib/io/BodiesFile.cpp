// constant/bodies (io/BodiesFile.h).
#include "io/BodiesFile.h"

#include "core/InputError.h"
#include "io/TimeFolders.h"

#include <yaml-cpp/yaml.h>

#include <sstream>

namespace fs = std::filesystem;

namespace sph {

void writeBodiesFile(const fs::path& file, int dimension, const std::vector<NamedBody>& bodies) {
    std::ostringstream s;
    s.precision(17);
    s << "# Rigid-body mass properties written by sphPreProcess (docs/preprocessing.md,\n"
         "# \"Boundary elements and bodies\"). Inertia about the centre of mass"
      << (dimension == 2 ? "; 2-D: per unit depth, Izz is the polar moment.\n" : ".\n");
    s << "dimension: " << dimension << "\n";
    if (bodies.empty()) {
        s << "bodies: {}\n";
    } else {
        s << "bodies:\n";
        for (const NamedBody& b : bodies) {
            const BodyMassProperties& p = b.properties;
            s << "  " << b.name << ":\n"
              << "    density: " << p.density << "\n"
              << "    volume: " << p.volume << "\n"
              << "    mass: " << p.mass << "\n"
              << "    centre: [" << p.centre[0] << ", " << p.centre[1] << ", " << p.centre[2] << "]\n"
              << "    inertia: [";
            for (int i = 0; i < 3; ++i)
                s << (i ? ", " : "") << "[" << p.inertia[i][0] << ", " << p.inertia[i][1] << ", "
                  << p.inertia[i][2] << "]";
            s << "]\n";
        }
    }
    writeTextAtomic(file, s.str());
}

std::vector<NamedBody> readBodiesFile(const fs::path& file) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) throw RunError(file.string() + ": bodies file does not exist");
    std::vector<NamedBody> out;
    try {
        const YAML::Node root = YAML::LoadFile(file.string());
        const int dimension = root["dimension"].as<int>();
        if (dimension != 2 && dimension != 3)
            throw RunError(file.string() + ": 'dimension' must be 2 or 3");
        for (const auto& kv : root["bodies"]) {
            NamedBody b;
            b.name = kv.first.as<std::string>();
            const YAML::Node n = kv.second;
            BodyMassProperties& p = b.properties;
            p.dimension = dimension;
            p.density = n["density"].as<double>();
            p.volume = n["volume"].as<double>();
            p.mass = n["mass"].as<double>();
            for (int k = 0; k < 3; ++k) p.centre[k] = n["centre"][k].as<double>();
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) p.inertia[i][j] = n["inertia"][i][j].as<double>();
            out.push_back(b);
        }
    } catch (const YAML::Exception& e) {
        throw RunError(file.string() + ": not a valid bodies file (" + e.what() + ")");
    }
    return out;
}

} // namespace sph
