// The checksum of a dataset over the whole lattice, which each rank computes
// from its own block: the sum, modulo 2^64, of one 64-bit term per element,
//
//   checksum = sum_i mix(bits_i XOR mix(i)),
//
// i the element's index in the global array in C order (x, then the
// components, fastest), bits_i its value's bits as an unsigned 64-bit integer
// (the IEEE-754 bits of a double, the two's complement of an int64, a uint8
// zero-extended), mix splitmix64's finalizer (a bijection that spreads every
// input bit over the output).
//
// Why this and not HDF5's Fletcher-32 filter: a sum of terms does not depend
// on the order in which they are added, so the ranks' shares add up to the
// same checksum however the lattice is cut (a checkpoint written on 2 ranks
// is verified on 1), in one MPI_Allreduce and no gathering of data; the
// datasets stay contiguous (Fletcher-32 needs chunks, parallel writes of
// filtered chunks need HDF5 1.10.2 or later and are the least exercised path
// of parallel HDF5); and, above all, Fletcher-32 passes a chunk zeroed whole
// together with its stored checksum (it sums from 0, so zeros check out as
// zeros), which is what a zeroed stretch of a file looks like. Here a zeroed
// element still changes its term, because the term depends on the index: a
// change of one element always changes the checksum (mix is a bijection), a
// change of many leaves it unchanged with a chance of 2^-64.
#pragma once

#include <mpi.h>

#include <cstdint>
#include <cstring>
#include <type_traits>

#include "hdf5_blocks.h"

namespace lbm::io {

inline constexpr const char* checksum_attribute = "checksum";  // uint64, on each checkpoint dataset

// splitmix64's finalizer (Steele, Lea & Flood 2014).
inline std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

template <class T>
std::uint64_t value_bits(T v) {
  static_assert(std::is_arithmetic_v<T> && (sizeof(T) == 8 || sizeof(T) == 1), "8-byte or 1-byte values");
  if constexpr (sizeof(T) == 8) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    return bits;
  } else {
    return std::uint64_t(static_cast<unsigned char>(v));
  }
}

// This rank's share of the checksum of the dataset `shape` describes;
// `values` is its block in block order (x fastest, components faster still).
template <class T>
std::uint64_t block_checksum(const BlockShape& shape, const T* values) {
  const auto& n = shape.lattice_size;
  const auto& o = shape.block.offset;
  const auto& s = shape.block.size;
  const std::uint64_t c = std::uint64_t(shape.components);
  std::uint64_t sum = 0;
  std::size_t k = 0;
  for (int z = 0; z < s[2]; ++z)
    for (int y = 0; y < s[1]; ++y) {
      const std::uint64_t row = std::uint64_t(o[0]) + std::uint64_t(n[0]) * (std::uint64_t(o[1] + y) +
                                                                         std::uint64_t(n[1]) * std::uint64_t(o[2] + z));
      const std::uint64_t first = row * c, count = std::uint64_t(s[0]) * c;
      for (std::uint64_t i = first; i < first + count; ++i, ++k) sum += mix64(value_bits(values[k]) ^ mix64(i));
    }
  return sum;
}

// The shares of all ranks of `comm` added (modulo 2^64); collective.
inline std::uint64_t sum_over_ranks(MPI_Comm comm, std::uint64_t share) {
  std::uint64_t total = 0;
  MPI_Allreduce(&share, &total, 1, MPI_UINT64_T, MPI_SUM, comm);
  return total;
}

}  // namespace lbm::io
