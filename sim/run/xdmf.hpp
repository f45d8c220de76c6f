// results.xmf: an XDMF 3 description of results.h5, so ParaView (its XDMF reader) opens a run as a
// time series without a converter: the blocks as points with their fields and axes, the ring
// layers as polylines with the segment tensions, the contacts as points with their force vectors.
// Each history record is one time step; the data stay in results.h5, the XML only points into it
// (hyperslabs of the growing datasets).
#pragma once

#include <string>

namespace pushbelt {

// Reads the shapes of `h5_path` and writes `xmf_path` (atomically); the HDF5 file is named
// relative to the XML's folder. Throws WriteError.
void write_xdmf(const std::string& h5_path, const std::string& xmf_path);

// The XML text for the HDF5 file `h5_path` (named `h5_name` inside the XML).
std::string xdmf_text(const std::string& h5_path, const std::string& h5_name);

}  // namespace pushbelt
