// fix lb/mbb: fluid field output (HDF5 files with an XDMF index, through
// lbm::FieldWriter), every `fields` LBM steps.
#include "fix_lb_mbb.h"
#include "lbm/field_writer.h"
#include "text_format.h"

using namespace LAMMPS_NS;

void FixLbMbb::setup_field_output()
{
  if (options_.fields_every <= 0) return;
  lbm::FieldWriterConfig out;
  out.folder = options_.fields_dir;
  out.basename = "fluid";
  out.lattice_size = {geometry_.cells[0], geometry_.cells[1], geometry_.cells[2]};
  out.block.offset = block_.offset;  // each rank writes its own block
  out.block.size = block_.size;
  out.scale.dx = geometry_.dx;
  out.scale.dt = units_->dt();
  out.scale.rho_f = units_->rho_f();
  out.scale.origin = geometry_.origin;
  out.units = options_.fields_units == "si"        ? lbm::OutputUnits::SI
              : options_.fields_units == "lattice" ? lbm::OutputUnits::Lattice
                                                   : lbm::OutputUnits::Both;
  try {
    field_writer_ = std::make_unique<lbm::FieldWriter>(out, world);
  } catch (const std::exception &e) {
    fail(lbdem::format("cannot set up the field output in '%s': %s", options_.fields_dir.c_str(), e.what()));
  }
  message(lbdem::format("fluid fields every %ld LBM steps to %s/fluid_*.h5, index %s", options_.fields_every,
                        options_.fields_dir.c_str(), field_writer_->xdmf_path().c_str()));
}

void FixLbMbb::write_fields()
{
  if (!field_writer_ || lattice_->time() % options_.fields_every != 0) return;
  const double time = options_.fields_units == "lattice" ? double(lattice_->time())
                                                         : units_->time_to_si(double(lattice_->time()));
  check_fluid_now();  // no garbage in the files
  try {
    if (frame_.moving()) {
      // In the deck's frame (lattice_frame.h): velocities plus U_f, cells
      // placed to the nearest cell of where the moving lattice has taken them.
      lbm::Fields fields = lattice_->fields();
      std::vector<lbm::CellFlag> flags = lbm::interior_flags(*lattice_);
      lbdem::fields_to_deck_frame(fields, flags, frame_, lattice_->time());
      field_writer_->write(lattice_->time(), time, fields, flags);
    } else {
      field_writer_->write(lattice_->time(), time, *lattice_);
    }
  } catch (const std::exception &e) {
    fail(lbdem::format("writing the fluid fields at LBM step %ld failed: %s", lattice_->time(), e.what()));
  }
}
