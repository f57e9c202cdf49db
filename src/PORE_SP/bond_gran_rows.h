/* PORE_SP: the per-atom rows of fix bond/gran/store and the store's files, host-independent
   (shared by the LIGGGHTS store ../fix_bond_gran_store.cpp and the LAMMPS store
   lammps/fix_bond_gran_store.cpp, which keep only the Fix plumbing and MPI):
   - a row (BondGranLayout, bond_gran_deck.h): header, maxbond bond slots, maxcontact
     contact slots; copied, packed (exchange, restart) and unpacked by its used slots only;
   - the global restart record (tag, layout version, "bonds formed");
   - the crack CSV opened anew or continued after a restart, and the VTK files.
   Functions that can fail return "" or the error message; the host raises it. */

#ifndef PORESP_BOND_GRAN_ROWS_H
#define PORESP_BOND_GRAN_ROWS_H

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "bond_gran_cracks.h"
#include "bond_gran_deck.h"

namespace BondGran {

// ---------------------------------------------------------------- rows
inline int row_size(int maxbond, int maxcontact)
{
  using namespace BondGranLayout;
  return H_SIZE + maxbond * B_SIZE + maxcontact * C_SIZE;
}
inline double *row_bond(double *row, int k) { return row + BondGranLayout::H_SIZE + k * BondGranLayout::B_SIZE; }
inline double *row_contact(double *row, int maxbond, int k)
{
  using namespace BondGranLayout;
  return row + H_SIZE + maxbond * B_SIZE + k * C_SIZE;
}
// header, bonds and contacts in use
inline int row_used(const double *row)
{
  using namespace BondGranLayout;
  return H_SIZE + static_cast<int>(row[H_NB]) * B_SIZE + static_cast<int>(row[H_NC]) * C_SIZE;
}
// Only the used slots are copied and only the header is cleared: no slot beyond the
// counts is ever read (slots are filled when a bond or contact is added), and touching
// whole rows (2.3 KB per atom at maxbond 14, maxcontact 20) made the start-up and the
// hosts' atom sorting move tens of MB for nothing.
inline void row_copy(double *src, double *dst, int maxbond)
{
  using namespace BondGranLayout;
  const int nb = static_cast<int>(src[H_NB]), nc = static_cast<int>(src[H_NC]);
  memcpy(dst, src, sizeof(double) * (H_SIZE + nb * B_SIZE));
  memcpy(row_contact(dst, maxbond, 0), row_contact(src, maxbond, 0), sizeof(double) * nc * C_SIZE);
}
inline void row_clear(double *row) { memset(row, 0, sizeof(double) * BondGranLayout::H_SIZE); }
// exchange/restart buffers carry only the used slots: header, bonds, contacts
inline int row_pack(double *row, int maxbond, double *buf)
{
  using namespace BondGranLayout;
  const int nb = static_cast<int>(row[H_NB]), nc = static_cast<int>(row[H_NC]);
  int m = 0;
  for (int c = 0; c < H_SIZE; ++c) buf[m++] = row[c];
  const double *b = row_bond(row, 0), *ct = row_contact(row, maxbond, 0);
  for (int k = 0; k < nb * B_SIZE; ++k) buf[m++] = b[k];
  for (int k = 0; k < nc * C_SIZE; ++k) buf[m++] = ct[k];
  return m;
}
// the values read, or -1 if the counts exceed the capacities (only the header is read then)
inline int row_unpack(double *row, int maxbond, int maxcontact, const double *buf)
{
  using namespace BondGranLayout;
  row_clear(row);
  int m = 0;
  for (int c = 0; c < H_SIZE; ++c) row[c] = buf[m++];
  const int nb = static_cast<int>(row[H_NB]), nc = static_cast<int>(row[H_NC]);
  if (nb > maxbond || nc > maxcontact) return -1;
  double *b = row_bond(row, 0), *ct = row_contact(row, maxbond, 0);
  for (int k = 0; k < nb * B_SIZE; ++k) b[k] = buf[m++];
  for (int k = 0; k < nc * C_SIZE; ++k) ct[k] = buf[m++];
  return m;
}
// the four dump columns of a row: intact bonds, broken in tension, in shear, contacts
inline void row_peratom(const double *row, double *pa)
{
  using namespace BondGranLayout;
  pa[0] = row[H_NB];
  pa[1] = row[H_BROKEN_T];
  pa[2] = row[H_BROKEN_S];
  pa[3] = row[H_NC];
}

// ---------------------------------------------------------------- global restart record
// A tag, the layout version of the per-atom rows, the "bonds formed" flag. The tag lets a
// file from an earlier row layout (which began with the flag, 0 or 1) stop with an ERROR
// instead of being read as garbage.
const int STORE_RESTART_N = 3;
inline void store_restart_record(int bonds_created, double list[STORE_RESTART_N])
{
  list[0] = 731.0e6;  // any value a 0/1 flag cannot be
  list[1] = 2.0;      // layout 2: bond slot with its normal (B_N), contact slot without a stamp
  list[2] = static_cast<double>(bonds_created);
}
inline std::string store_restart_read(const double *list, int &bonds_created)
{
  double want[STORE_RESTART_N];
  store_restart_record(0, want);
  if (list[0] != want[0] || list[1] != want[1])
    return "Pair bond/gran: the restart file holds bonds in an older layout (written before the "
           "bond frame was stored); rebond from the data file, or rerun with the version that wrote it";
  bonds_created = static_cast<int>(list[2]);
  return "";
}

// ---------------------------------------------------------------- crack files (rank 0)
// Opens the break file for the run. A fresh store starts it anew; a store read from a
// restart file (restarted) continues it: the records up to the restart step are kept (also
// in records, so the VTK files stay cumulative), later ones (from a run that went on past
// the restart and is being redone) dropped. warning: set when an old file had another
// format (it is started anew). "" or the error; fp open on success.
inline std::string crack_csv_open(const std::string &path, bool restarted, long long step,
                                  std::vector<double> &records, FILE *&fp, std::string &warning)
{
  std::vector<std::string> kept;
  warning.clear();
  if (restarted) {
    FILE *in = fopen(path.c_str(), "r");
    if (in) {
      char buf[4096];
      bool header_ok = false;
      if (fgets(buf, sizeof(buf), in)) header_ok = strncmp(buf, crack_csv_header(), strlen(crack_csv_header())) == 0;
      if (!header_ok) warning = "Pair bond/gran: break_file " + path + " has another format; it is started anew";
      while (header_ok && fgets(buf, sizeof(buf), in)) {
        std::string line(buf);
        while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
        double r[CR_SIZE];
        if (!crack_csv_parse(line, r) || r[CR_STEP] > step) continue;
        kept.push_back(line);
        records.insert(records.end(), r, r + CR_SIZE);
      }
      fclose(in);
    }
  }
  fp = fopen(path.c_str(), "w");
  if (!fp) return "Pair bond/gran: cannot open break_file " + path + " for writing";
  fprintf(fp, "%s\n", crack_csv_header());
  for (const std::string &l : kept) fprintf(fp, "%s\n", l.c_str());
  fflush(fp);
  return "";
}

// PREFIX_<step>.vtp with every crack so far; "" or the error
inline std::string crack_vtk_write(const std::string &prefix, long long step, double time,
                                   const std::vector<double> &records)
{
  char name[1024];
  snprintf(name, sizeof(name), "%s_%lld.vtp", prefix.c_str(), step);
  FILE *fp = fopen(name, "w");
  if (!fp) return std::string("Pair bond/gran: cannot open break_vtk file ") + name + " for writing";
  crack_vtp(fp, records.data(), records.size() / CR_SIZE, time, static_cast<double>(step));
  fclose(fp);
  return "";
}

}  // namespace BondGran

#endif
