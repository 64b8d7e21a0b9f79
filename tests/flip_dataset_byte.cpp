// flip_dataset_byte FILE DATASET: flips the lowest bit of the first byte of DATASET's values in
// the HDF5 file FILE, in place, as a bad disk or a bad copy would; the file stays readable HDF5.
// cli_checkpoints damages a checkpoint with it.

#include <hdf5.h>

#include <cstdio>

int main(int argc, char* argv[]) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: flip_dataset_byte FILE DATASET\n");
    return 2;
  }
  const hid_t file = H5Fopen(argv[1], H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t set = file < 0 ? -1 : H5Dopen2(file, argv[2], H5P_DEFAULT);
  const haddr_t offset = set < 0 ? HADDR_UNDEF : H5Dget_offset(set);
  if (set >= 0)
    H5Dclose(set);
  if (file >= 0)
    H5Fclose(file);
  if (offset == HADDR_UNDEF) {
    std::fprintf(stderr, "flip_dataset_byte: no contiguous dataset %s in %s\n", argv[2], argv[1]);
    return 1;
  }
  std::FILE* raw = std::fopen(argv[1], "r+b");
  if (raw == nullptr || std::fseek(raw, static_cast<long>(offset), SEEK_SET) != 0)
    return 1;
  const int byte = std::fgetc(raw);
  if (byte == EOF || std::fseek(raw, static_cast<long>(offset), SEEK_SET) != 0 ||
      std::fputc(byte ^ 1, raw) == EOF || std::fclose(raw) != 0)
    return 1;
  return 0;
}
