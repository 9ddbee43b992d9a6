// Writes the .pvd collection XML.
#include "io/pvd_index.hpp"

#include "io/atomic_file.hpp"

#include <iomanip>
#include <sstream>

namespace sph::io {

void PvdIndex::addFrame(double time, const std::string& relativeFile) {
    entries_.push_back({time, relativeFile});
    write();
}

void PvdIndex::restore(std::vector<Entry> entries) {
    entries_ = std::move(entries);
    write();
}

void PvdIndex::write() const {
    std::ostringstream xml;
    xml << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
    xml << std::setprecision(12);
    for (const Entry& e : entries_)
        xml << "    <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"0\" file=\"" << e.file
            << "\"/>\n";
    xml << "  </Collection>\n</VTKFile>\n";
    writeFileAtomically(path_, xml.str());
}

} // namespace sph::io
