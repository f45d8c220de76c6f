// results.h5 of a run directory (docs/outputs.md): the superset of the CSV and JSON files, in one
// HDF5 file a researcher reads with h5py, MATLAB or ParaView (through results.xmf):
//   /            attributes: the resolved scenario (YAML text), the program version, the units
//   /series      every column of timeseries.csv, one dataset each, one value per sample
//   /blocks      every block at each history record: position, quaternion, velocity, angular
//                velocity, compression
//   /rings       every ring node at each history record: position, segment tension
//   /contacts    the per-contact records of each history record (sim/run/contact_records.hpp), as
//                flat tables with each record's first row and row count
//   /wear        the maps and the F-v diagram (sim/run/wear_maps.hpp)
// History records are taken every `history_interval` of simulated time; without one, the end state
// is the one record, so the groups are never empty. The file is flushed at every checkpoint and
// the row counts go into the checkpoint, so a resumed run cuts what came after it and goes on.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sim/core/hdf5_file.hpp"
#include "sim/engine/data.hpp"
#include "sim/engine/measurement.hpp"
#include "sim/engine/model.hpp"
#include "sim/run/contact_records.hpp"
#include "sim/run/wear_maps.hpp"

namespace pushbelt {

class StateArchive;

struct HistoryOptions {
  double interval = 0;         // simulated seconds between records; 0: the end state only
  ContactSelection contacts;   // which contact points a record holds
};

// Steps between history records for a model (0: none but the end).
long history_steps(const Model& m, const HistoryOptions& o);

// The rows of each table at a checkpoint, and the recorders' state: what a resumed run needs.
struct ResultsProgress {
  long long series = 0, history = 0, contact_rows = 0, fv = 0, passes = 0;
};

class ResultsFile {
 public:
  // Creates `path` for a new run and writes its root attributes and fixed arrays.
  ResultsFile(const Model& m, const std::string& path, const HistoryOptions& options, const std::string& scenario_yaml);
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;
  // Opens the file of a run that resumes, with the state save_state() gave its checkpoint: every
  // table is cut to the rows it counts, and the recorders go on from it. Throws WriteError when the
  // file cannot be opened, InputError (naming `path`) when the state does not fit the Model.
  ResultsFile(const Model& m, const std::string& path, const std::string& saved_state);
  ~ResultsFile();

  // Whether history records are taken (the steps that make them capture their contacts).
  bool records_history() const { return history_steps_ > 0; }
  // Whether the step that makes step number k's state must capture its contacts.
  bool records_step(long k) const { return history_steps_ > 0 && k % history_steps_ == 0; }
  // One sample: a /series row, and the blocks followed through the pulleys (/wear/passes).
  void add_sample(const Model& m, const Data& d, const std::vector<double>& series_row);
  // One history record of the state in d (its contacts captured by the step that made it, or
  // evaluated again here when `captured` is false).
  void add_record(const Model& m, const Data& d, bool captured);
  // One sample into the wear maps of the steady state (`steady`) or of the run's last window: the
  // run keeps the one whose averages it reports (as it does with the distributions).
  void add_window_sample(const Model& m, const Data& d, bool steady) { (steady ? wear_steady_ : wear_tail_).add(m, d); }
  // The end of the run: the end state as a record when none was taken at it, the wear maps of the
  // steady state or of the last window, then flushed and closed. Throws WriteError.
  void finish(const Model& m, const Data& d, bool steady);

  // Flushes to the disk and returns the state a checkpoint keeps (row counts, recorders).
  std::string save_state();

 private:
  void open_tables(bool create, const Model& m);
  void write_passes(const Model& m, const Data& d);
  ResultsProgress progress() const;
  H5File file_;
  HistoryOptions options_;
  long history_steps_ = 0;
  std::vector<std::string> series_names_;
  std::vector<H5Table> series_;
  H5Table record_time_, block_pos_, block_quat_, block_vel_, block_omega_, block_compression_, block_running_, block_radial_;
  H5Table ring_pos_, ring_tension_;
  H5Table contact_time_, contact_offset_, contact_count_;
  struct ContactTables;
  std::unique_ptr<ContactTables> contact_;
  struct FvTables;
  std::unique_ptr<FvTables> fv_;
  ContactRecorder recorder_;
  ContactRows rows_;
  // The maps of the two windows; the steady one also follows the blocks' passes, for the run.
  WearMaps wear_steady_, wear_tail_;
  std::vector<FvSample> fv_samples_;
  std::vector<BlockPass> passes_;
  double last_record_time_ = -1;
};

// The units of timeseries.csv's columns (by name), as results.h5 writes them.
std::string series_unit(const std::string& column);

}  // namespace pushbelt
