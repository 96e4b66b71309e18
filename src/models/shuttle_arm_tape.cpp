// The compiled sweeps of the tape of the shuttle-arm dynamics of data/models/shuttle_arm.yaml:
// 925 nodes, 14 directions in rows of 16, fingerprint 4904229796061476188.
// Written by dcol::ad::compiled_tape_source; do not edit, write it again when the
// function changes (a stale file is never used, see dcol/ad/compiled_tape.hpp).
#include <cmath>
#include <limits>

#include "dcol/ad/compiled_tape.hpp"
#include "dcol/ad/tape_ops.hpp"
#include "dcol/core/vector_clones.hpp"

// clang-format off
namespace {

using dcol::ad::TapeNode;
using dcol::ad::TapeOp;
using dcol::ad::TapePartials;
using dcol::ad::tape_partials;
using dcol::ad::tape_value;

DCOL_VECTOR_CLONES void forward(const double* __restrict z, double* __restrict v, double* __restrict t, double* __restrict packed) {
  v[0] = z[15];
  v[1] = z[14];
  t[29] = 1.0;
  v[2] = z[13];
  t[44] = 1.0;
  v[3] = z[12];
  t[59] = 1.0;
  v[4] = z[11];
  t[74] = 1.0;
  for (int i = 8; i < 12; ++i) packed[-8 + i] = t[64 + i];
  v[5] = z[10];
  t[89] = 1.0;
  for (int i = 8; i < 12; ++i) packed[-4 + i] = t[80 + i];
  v[6] = z[9];
  t[103] = 1.0;
  for (int i = 4; i < 8; ++i) packed[4 + i] = t[96 + i];
  v[7] = z[8];
  t[120] = 1.0;
  for (int i = 8; i < 12; ++i) packed[4 + i] = t[112 + i];
  v[8] = z[7];
  t[134] = 1.0;
  for (int i = 4; i < 8; ++i) packed[12 + i] = t[128 + i];
  v[9] = z[6];
  t[148] = 1.0;
  for (int i = 4; i < 8; ++i) packed[16 + i] = t[144 + i];
  v[10] = z[5];
  t[161] = 1.0;
  for (int i = 0; i < 4; ++i) packed[24 + i] = t[160 + i];
  v[11] = z[4];
  t[176] = 1.0;
  for (int i = 0; i < 4; ++i) packed[28 + i] = t[176 + i];
  v[12] = z[3];
  t[194] = 1.0;
  for (int i = 0; i < 4; ++i) packed[32 + i] = t[192 + i];
  v[13] = z[2];
  t[213] = 1.0;
  for (int i = 4; i < 8; ++i) packed[32 + i] = t[208 + i];
  v[14] = z[1];
  t[227] = 1.0;
  for (int i = 0; i < 4; ++i) packed[40 + i] = t[224 + i];
  v[15] = z[0];
  {
  const double sine = std::sin(v[14]), cosine = std::cos(v[14]);
  v[16] = sine;
  for (int i = 0; i < 4; ++i) t[256 + i] = cosine * t[224 + i];
  for (int i = 0; i < 4; ++i) packed[44 + i] = t[256 + i];
  }
  {
  const double sine = std::sin(v[13]), cosine = std::cos(v[13]);
  v[17] = sine;
  for (int i = 4; i < 8; ++i) t[272 + i] = cosine * t[208 + i];
  for (int i = 4; i < 8; ++i) packed[44 + i] = t[272 + i];
  }
  {
  const double sine = std::sin(v[12]), cosine = std::cos(v[12]);
  v[18] = sine;
  for (int i = 0; i < 4; ++i) t[288 + i] = cosine * t[192 + i];
  }
  {
  const double sine = std::sin(v[11]), cosine = std::cos(v[11]);
  v[19] = sine;
  for (int i = 0; i < 4; ++i) t[304 + i] = cosine * t[176 + i];
  for (int i = 0; i < 4; ++i) packed[52 + i] = t[304 + i];
  }
  {
  const double sine = std::sin(v[10]), cosine = std::cos(v[10]);
  v[20] = sine;
  for (int i = 0; i < 4; ++i) t[320 + i] = cosine * t[160 + i];
  }
  {
  const double sine = std::sin(v[14]), cosine = std::cos(v[14]);
  v[21] = cosine;
  for (int i = 0; i < 4; ++i) t[336 + i] = (-sine) * t[224 + i];
  for (int i = 0; i < 4; ++i) packed[56 + i] = t[336 + i];
  }
  {
  const double sine = std::sin(v[13]), cosine = std::cos(v[13]);
  v[22] = cosine;
  for (int i = 4; i < 8; ++i) t[352 + i] = (-sine) * t[208 + i];
  for (int i = 4; i < 8; ++i) packed[56 + i] = t[352 + i];
  }
  {
  const double sine = std::sin(v[12]), cosine = std::cos(v[12]);
  v[23] = cosine;
  for (int i = 0; i < 4; ++i) t[368 + i] = (-sine) * t[192 + i];
  for (int i = 0; i < 4; ++i) packed[64 + i] = t[368 + i];
  }
  {
  const double sine = std::sin(v[11]), cosine = std::cos(v[11]);
  v[24] = cosine;
  for (int i = 0; i < 4; ++i) t[384 + i] = (-sine) * t[176 + i];
  for (int i = 0; i < 4; ++i) packed[68 + i] = t[384 + i];
  }
  {
  const double sine = std::sin(v[10]), cosine = std::cos(v[10]);
  v[25] = cosine;
  for (int i = 0; i < 4; ++i) t[400 + i] = (-sine) * t[160 + i];
  for (int i = 0; i < 4; ++i) packed[72 + i] = t[400 + i];
  }
  v[26] = v[22] * v[8];
  for (int i = 4; i < 8; ++i) t[416 + i] = v[8] * t[352 + i] + v[22] * t[128 + i];
  v[27] = v[21] * v[9];
  for (int i = 0; i < 8; ++i) t[432 + i] = v[9] * t[336 + i] + v[21] * t[144 + i];
  for (int i = 0; i < 8; ++i) packed[76 + i] = t[432 + i];
  v[28] = v[17] * v[27];
  for (int i = 0; i < 8; ++i) t[448 + i] = v[27] * t[272 + i] + v[17] * t[432 + i];
  v[29] = v[22] * v[27];
  for (int i = 0; i < 8; ++i) t[464 + i] = v[27] * t[352 + i] + v[22] * t[432 + i];
  v[30] = v[17] * v[8];
  for (int i = 4; i < 8; ++i) t[480 + i] = v[8] * t[272 + i] + v[17] * t[128 + i];
  v[31] = v[16] * v[9];
  for (int i = 0; i < 8; ++i) t[496 + i] = v[9] * t[256 + i] + v[16] * t[144 + i];
  v[32] = v[9] * v[8];
  for (int i = 4; i < 8; ++i) t[512 + i] = v[8] * t[144 + i] + v[9] * t[128 + i];
  for (int i = 4; i < 8; ++i) packed[80 + i] = t[512 + i];
  v[33] = v[21] * v[32];
  for (int i = 0; i < 8; ++i) t[528 + i] = v[32] * t[336 + i] + v[21] * t[512 + i];
  v[34] = v[16] * v[32];
  for (int i = 0; i < 8; ++i) t[544 + i] = v[32] * t[256 + i] + v[16] * t[512 + i];
  for (int i = 0; i < 8; ++i) packed[88 + i] = t[544 + i];
  v[35] = v[17] * v[34];
  for (int i = 0; i < 8; ++i) t[560 + i] = v[34] * t[272 + i] + v[17] * t[544 + i];
  v[36] = v[22] * v[34];
  for (int i = 0; i < 8; ++i) t[576 + i] = v[34] * t[352 + i] + v[22] * t[544 + i];
  {
  static constexpr TapeNode n{TapeOp::kNeg, 33, -1, (0x0p+0)};
  v[37] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 37);
  for (int i = 0; i < 8; ++i) t[592 + i] = d.a * t[528 + i];
  }
  {
  static constexpr TapeNode n{TapeOp::kNeg, 20, -1, (0x0p+0)};
  v[38] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 38);
  for (int i = 0; i < 4; ++i) t[608 + i] = d.a * t[320 + i];
  for (int i = 0; i < 4; ++i) packed[96 + i] = t[608 + i];
  }
  {
  static constexpr TapeNode n{TapeOp::kNeg, 18, -1, (0x0p+0)};
  v[39] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 39);
  for (int i = 0; i < 4; ++i) t[624 + i] = d.a * t[288 + i];
  for (int i = 0; i < 4; ++i) packed[100 + i] = t[624 + i];
  }
  {
  static constexpr TapeNode n{TapeOp::kNeg, 6, -1, (0x0p+0)};
  v[40] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 40);
  for (int i = 4; i < 8; ++i) t[640 + i] = d.a * t[96 + i];
  for (int i = 4; i < 8; ++i) packed[100 + i] = t[640 + i];
  }
  {
  static constexpr TapeNode n{TapeOp::kNeg, 4, -1, (0x0p+0)};
  v[41] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 41);
  for (int i = 8; i < 12; ++i) t[656 + i] = d.a * t[64 + i];
  for (int i = 8; i < 12; ++i) packed[100 + i] = t[656 + i];
  }
  v[42] = v[38] * (-0x1.6f60000000001p+14);
  for (int i = 0; i < 4; ++i) t[672 + i] = (-0x1.6f60000000001p+14) * t[608 + i];
  v[43] = v[38] * (0x1.6f60000000001p+14);
  for (int i = 0; i < 4; ++i) t[688 + i] = (0x1.6f60000000001p+14) * t[608 + i];
  for (int i = 0; i < 4; ++i) packed[112 + i] = t[688 + i];
  v[44] = v[43] * (-0x1.c7ae147ae147bp+2);
  for (int i = 0; i < 4; ++i) t[704 + i] = (-0x1.c7ae147ae147bp+2) * t[688 + i];
  v[45] = v[25] * (-0x1.6f60000000001p+14);
  for (int i = 0; i < 4; ++i) t[720 + i] = (-0x1.6f60000000001p+14) * t[400 + i];
  for (int i = 0; i < 4; ++i) packed[116 + i] = t[720 + i];
  v[46] = v[45] * (0x1.c7ae147ae147bp+2);
  for (int i = 0; i < 4; ++i) t[736 + i] = (0x1.c7ae147ae147bp+2) * t[720 + i];
  v[47] = v[25] * (0x1.6f60000000001p+14);
  for (int i = 0; i < 4; ++i) t[752 + i] = (0x1.6f60000000001p+14) * t[400 + i];
  v[48] = v[47] * (-0x1.c7ae147ae147bp+2);
  for (int i = 0; i < 4; ++i) t[768 + i] = (-0x1.c7ae147ae147bp+2) * t[752 + i];
  v[49] = v[47] * (-0x1.c7ae147ae147bp+2);
  for (int i = 0; i < 4; ++i) t[784 + i] = (-0x1.c7ae147ae147bp+2) * t[752 + i];
  v[50] = v[47] * (0x1.c7ae147ae147bp+2);
  for (int i = 0; i < 4; ++i) t[800 + i] = (0x1.c7ae147ae147bp+2) * t[752 + i];
  v[51] = v[50] * (0x1p+1);
  for (int i = 0; i < 4; ++i) t[816 + i] = (0x1p+1) * t[800 + i];
  v[52] = v[12] * (0x1p+1);
  for (int i = 0; i < 4; ++i) t[832 + i] = (0x1p+1) * t[192 + i];
  for (int i = 0; i < 4; ++i) packed[120 + i] = t[832 + i];
  v[53] = v[11] * (0x1p+1);
  for (int i = 0; i < 4; ++i) t[848 + i] = (0x1p+1) * t[176 + i];
  for (int i = 0; i < 4; ++i) packed[124 + i] = t[848 + i];
  v[54] = v[10] * (0x1p+1);
  for (int i = 0; i < 4; ++i) t[864 + i] = (0x1p+1) * t[160 + i];
  for (int i = 0; i < 4; ++i) packed[128 + i] = t[864 + i];
  v[55] = v[19] * v[45];
  for (int i = 0; i < 4; ++i) t[880 + i] = v[45] * t[304 + i] + v[19] * t[720 + i];
  v[56] = v[24] * v[45];
  for (int i = 0; i < 4; ++i) t[896 + i] = v[45] * t[384 + i] + v[24] * t[720 + i];
  v[57] = v[19] * v[43];
  for (int i = 0; i < 4; ++i) t[912 + i] = v[43] * t[304 + i] + v[19] * t[688 + i];
  v[58] = v[24] * v[43];
  for (int i = 0; i < 4; ++i) t[928 + i] = v[43] * t[384 + i] + v[24] * t[688 + i];
  v[59] = v[51] + (0x1.5b3d88888888ap+18);
  for (int i = 0; i < 4; ++i) t[944 + i] = t[816 + i];
  v[60] = v[59] + (0x1.3a7ef9db22d0ep+1);
  for (int i = 0; i < 4; ++i) t[960 + i] = t[944 + i];
  v[61] = v[60] + (0x1.05p+10);
  for (int i = 0; i < 4; ++i) t[976 + i] = t[960 + i];
  v[62] = v[47] + (0x1.64p+9);
  for (int i = 0; i < 4; ++i) t[992 + i] = t[752 + i];
  v[63] = v[62] + (0x1.2c6p+14);
  for (int i = 0; i < 4; ++i) t[1008 + i] = t[992 + i];
  for (int i = 0; i < 4; ++i) packed[132 + i] = t[1008 + i];
  v[64] = v[46] + (-0x1.a48ad0369d039p+17);
  for (int i = 0; i < 4; ++i) t[1024 + i] = t[736 + i];
  v[65] = v[19] * v[63];
  for (int i = 0; i < 4; ++i) t[1040 + i] = v[63] * t[304 + i] + v[19] * t[1008 + i];
  v[66] = v[24] * v[63];
  for (int i = 0; i < 4; ++i) t[1056 + i] = v[63] * t[384 + i] + v[24] * t[1008 + i];
  v[67] = v[19] * v[63];
  for (int i = 0; i < 4; ++i) t[1072 + i] = v[63] * t[304 + i] + v[19] * t[1008 + i];
  v[68] = v[24] * v[63];
  for (int i = 0; i < 4; ++i) t[1088 + i] = v[63] * t[384 + i] + v[24] * t[1008 + i];
  v[69] = v[58] + v[67];
  for (int i = 0; i < 4; ++i) t[1104 + i] = t[928 + i] + t[1072 + i];
  v[70] = v[31] + v[7];
  for (int i = 0; i < 12; ++i) t[1120 + i] = t[496 + i] + t[112 + i];
  for (int i = 0; i < 12; ++i) packed[136 + i] = t[1120 + i];
  v[71] = v[29] + v[30];
  for (int i = 0; i < 8; ++i) t[1136 + i] = t[464 + i] + t[480 + i];
  for (int i = 0; i < 8; ++i) packed[148 + i] = t[1136 + i];
  v[72] = v[71] * (0x1.0eb851eb851ecp+2);
  for (int i = 0; i < 8; ++i) t[1152 + i] = (0x1.0eb851eb851ecp+2) * t[1136 + i];
  v[73] = v[71] * (-0x1.3333333333333p-2);
  for (int i = 0; i < 8; ++i) t[1168 + i] = (-0x1.3333333333333p-2) * t[1136 + i];
  v[74] = v[71] * (0x1.7a29655051eb7p+23);
  for (int i = 0; i < 8; ++i) t[1184 + i] = (0x1.7a29655051eb7p+23) * t[1136 + i];
  for (int i = 0; i < 8; ++i) packed[156 + i] = t[1184 + i];
  v[75] = v[70] * (0x1.6b851eb851eb8p-1);
  for (int i = 0; i < 12; ++i) t[1200 + i] = (0x1.6b851eb851eb8p-1) * t[1120 + i];
  v[76] = v[70] * (-0x1.0eb851eb851ecp+2);
  for (int i = 0; i < 12; ++i) t[1216 + i] = (-0x1.0eb851eb851ecp+2) * t[1120 + i];
  v[77] = v[70] * (0x1.7feea77051eb7p+23);
  for (int i = 0; i < 12; ++i) t[1232 + i] = (0x1.7feea77051eb7p+23) * t[1120 + i];
  for (int i = 0; i < 12; ++i) packed[164 + i] = t[1232 + i];
  v[78] = v[69] * (-0x1.3333333333333p-1);
  for (int i = 0; i < 4; ++i) t[1248 + i] = (-0x1.3333333333333p-1) * t[1104 + i];
  v[79] = v[69] * (-0x1.3333333333333p-1);
  for (int i = 0; i < 4; ++i) t[1264 + i] = (-0x1.3333333333333p-1) * t[1104 + i];
  v[80] = v[69] * (0x1.3333333333333p-1);
  for (int i = 0; i < 4; ++i) t[1280 + i] = (0x1.3333333333333p-1) * t[1104 + i];
  v[81] = v[80] * (0x1p+1);
  for (int i = 0; i < 4; ++i) t[1296 + i] = (0x1p+1) * t[1280 + i];
  v[82] = v[71] * v[77];
  for (int i = 0; i < 12; ++i) t[1312 + i] = v[77] * t[1136 + i] + v[71] * t[1232 + i];
  v[83] = v[70] * v[74];
  for (int i = 0; i < 12; ++i) t[1328 + i] = v[74] * t[1120 + i] + v[70] * t[1184 + i];
  v[84] = v[7] * v[71];
  for (int i = 0; i < 12; ++i) t[1344 + i] = v[71] * t[112 + i] + v[7] * t[1136 + i];
  v[85] = v[39] * v[71];
  for (int i = 0; i < 8; ++i) t[1360 + i] = v[71] * t[624 + i] + v[39] * t[1136 + i];
  v[86] = v[23] * v[71];
  for (int i = 0; i < 8; ++i) t[1376 + i] = v[71] * t[368 + i] + v[23] * t[1136 + i];
  v[87] = v[35] - v[84];
  for (int i = 0; i < 12; ++i) t[1392 + i] = t[560 + i] - t[1344 + i];
  v[88] = v[83] - v[82];
  for (int i = 0; i < 12; ++i) t[1408 + i] = t[1328 + i] - t[1312 + i];
  v[89] = v[70] - v[6];
  for (int i = 0; i < 12; ++i) t[1424 + i] = t[1120 + i] - t[96 + i];
  for (int i = 0; i < 12; ++i) packed[176 + i] = t[1424 + i];
  v[90] = v[68] - v[57];
  for (int i = 0; i < 4; ++i) t[1440 + i] = t[1088 + i] - t[912 + i];
  for (int i = 0; i < 4; ++i) packed[188 + i] = t[1440 + i];
  v[91] = v[26] - v[28];
  for (int i = 0; i < 8; ++i) t[1456 + i] = t[416 + i] - t[448 + i];
  for (int i = 0; i < 8; ++i) packed[192 + i] = t[1456 + i];
  v[92] = v[7] * v[91];
  for (int i = 0; i < 12; ++i) t[1472 + i] = v[91] * t[112 + i] + v[7] * t[1456 + i];
  v[93] = v[39] * v[91];
  for (int i = 0; i < 8; ++i) t[1488 + i] = v[91] * t[624 + i] + v[39] * t[1456 + i];
  v[94] = v[23] * v[91];
  for (int i = 0; i < 8; ++i) t[1504 + i] = v[91] * t[368 + i] + v[23] * t[1456 + i];
  v[95] = v[91] * v[74];
  for (int i = 0; i < 8; ++i) t[1520 + i] = v[74] * t[1456 + i] + v[91] * t[1184 + i];
  v[96] = v[91] * v[77];
  for (int i = 0; i < 12; ++i) t[1536 + i] = v[77] * t[1456 + i] + v[91] * t[1232 + i];
  v[97] = v[39] * v[90];
  for (int i = 0; i < 4; ++i) t[1552 + i] = v[90] * t[624 + i] + v[39] * t[1440 + i];
  for (int i = 0; i < 4; ++i) packed[200 + i] = t[1552 + i];
  v[98] = v[97] * v[97];
  for (int i = 0; i < 4; ++i) t[1568 + i] = v[97] * t[1552 + i] + v[97] * t[1552 + i];
  v[99] = v[97] * v[6];
  for (int i = 0; i < 8; ++i) t[1584 + i] = v[6] * t[1552 + i] + v[97] * t[96 + i];
  v[100] = v[23] * v[90];
  for (int i = 0; i < 4; ++i) t[1600 + i] = v[90] * t[368 + i] + v[23] * t[1440 + i];
  for (int i = 0; i < 4; ++i) packed[204 + i] = t[1600 + i];
  v[101] = v[100] * v[100];
  for (int i = 0; i < 4; ++i) t[1616 + i] = v[100] * t[1600 + i] + v[100] * t[1600 + i];
  v[102] = v[100] * v[6];
  for (int i = 0; i < 8; ++i) t[1632 + i] = v[6] * t[1600 + i] + v[100] * t[96 + i];
  v[103] = v[39] * v[90];
  for (int i = 0; i < 4; ++i) t[1648 + i] = v[90] * t[624 + i] + v[39] * t[1440 + i];
  v[104] = v[23] * v[90];
  for (int i = 0; i < 4; ++i) t[1664 + i] = v[90] * t[368 + i] + v[23] * t[1440 + i];
  v[105] = v[19] * v[89];
  for (int i = 0; i < 12; ++i) t[1680 + i] = v[89] * t[304 + i] + v[19] * t[1424 + i];
  v[106] = v[24] * v[89];
  for (int i = 0; i < 12; ++i) t[1696 + i] = v[89] * t[384 + i] + v[24] * t[1424 + i];
  v[107] = v[104] * (-0x1.3333333333333p-2);
  for (int i = 0; i < 4; ++i) t[1712 + i] = (-0x1.3333333333333p-2) * t[1664 + i];
  v[108] = v[104] * (-0x1.0eb851eb851ecp+2);
  for (int i = 0; i < 4; ++i) t[1728 + i] = (-0x1.0eb851eb851ecp+2) * t[1664 + i];
  v[109] = v[104] * (-0x1.0eb851eb851ecp+2);
  for (int i = 0; i < 4; ++i) t[1744 + i] = (-0x1.0eb851eb851ecp+2) * t[1664 + i];
  v[110] = v[104] * (-0x1.6b851eb851eb8p-1);
  for (int i = 0; i < 4; ++i) t[1760 + i] = (-0x1.6b851eb851eb8p-1) * t[1664 + i];
  v[111] = v[104] * (0x1.0eb851eb851ecp+2);
  for (int i = 0; i < 4; ++i) t[1776 + i] = (0x1.0eb851eb851ecp+2) * t[1664 + i];
  v[112] = v[100] * (-0x1.0eb851eb851ecp+2);
  for (int i = 0; i < 4; ++i) t[1792 + i] = (-0x1.0eb851eb851ecp+2) * t[1600 + i];
  v[113] = v[100] * (0x1.3333333333333p-2);
  for (int i = 0; i < 4; ++i) t[1808 + i] = (0x1.3333333333333p-2) * t[1600 + i];
  v[114] = v[97] * (0x1.6b851eb851eb8p-1);
  for (int i = 0; i < 4; ++i) t[1824 + i] = (0x1.6b851eb851eb8p-1) * t[1552 + i];
  v[115] = v[97] * (-0x1.3333333333333p-2);
  for (int i = 0; i < 4; ++i) t[1840 + i] = (-0x1.3333333333333p-2) * t[1552 + i];
  v[116] = v[91] * (-0x1.6b851eb851eb8p-1);
  for (int i = 0; i < 8; ++i) t[1856 + i] = (-0x1.6b851eb851eb8p-1) * t[1456 + i];
  v[117] = v[91] * (0x1.3333333333333p-2);
  for (int i = 0; i < 8; ++i) t[1872 + i] = (0x1.3333333333333p-2) * t[1456 + i];
  v[118] = v[91] * (0x1.c307dep+19);
  for (int i = 0; i < 8; ++i) t[1888 + i] = (0x1.c307dep+19) * t[1456 + i];
  for (int i = 0; i < 8; ++i) packed[208 + i] = t[1888 + i];
  v[119] = v[90] * (-0x1.3333333333333p-1);
  for (int i = 0; i < 4; ++i) t[1904 + i] = (-0x1.3333333333333p-1) * t[1440 + i];
  v[120] = v[89] * (0x1.83126e978d4fep-2);
  for (int i = 0; i < 12; ++i) t[1920 + i] = (0x1.83126e978d4fep-2) * t[1424 + i];
  for (int i = 0; i < 12; ++i) packed[216 + i] = t[1920 + i];
  {
  static constexpr TapeNode n{TapeOp::kNeg, 103, -1, (0x0p+0)};
  v[121] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 121);
  for (int i = 0; i < 4; ++i) t[1936 + i] = d.a * t[1648 + i];
  }
  {
  static constexpr TapeNode n{TapeOp::kNeg, 87, -1, (0x0p+0)};
  v[122] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 122);
  for (int i = 0; i < 12; ++i) t[1952 + i] = d.a * t[1392 + i];
  }
  {
  static constexpr TapeNode n{TapeOp::kNeg, 43, -1, (0x0p+0)};
  v[123] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 123);
  for (int i = 0; i < 4; ++i) t[1968 + i] = d.a * t[688 + i];
  for (int i = 0; i < 4; ++i) packed[228 + i] = t[1968 + i];
  }
  {
  static constexpr TapeNode n{TapeOp::kNeg, 42, -1, (0x0p+0)};
  v[124] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 124);
  for (int i = 0; i < 4; ++i) t[1984 + i] = d.a * t[672 + i];
  for (int i = 0; i < 4; ++i) packed[232 + i] = t[1984 + i];
  }
  v[125] = v[19] * v[124];
  for (int i = 0; i < 4; ++i) t[2000 + i] = v[124] * t[304 + i] + v[19] * t[1984 + i];
  v[126] = v[24] * v[124];
  for (int i = 0; i < 4; ++i) t[2016 + i] = v[124] * t[384 + i] + v[24] * t[1984 + i];
  v[127] = v[19] * v[123];
  for (int i = 0; i < 4; ++i) t[2032 + i] = v[123] * t[304 + i] + v[19] * t[1968 + i];
  v[128] = v[24] * v[123];
  for (int i = 0; i < 4; ++i) t[2048 + i] = v[123] * t[384 + i] + v[24] * t[1968 + i];
  v[129] = v[71] * v[118];
  for (int i = 0; i < 8; ++i) t[2064 + i] = v[118] * t[1136 + i] + v[71] * t[1888 + i];
  v[130] = v[70] * v[118];
  for (int i = 0; i < 12; ++i) t[2080 + i] = v[118] * t[1120 + i] + v[70] * t[1888 + i];
  v[131] = v[96] - v[130];
  for (int i = 0; i < 12; ++i) t[2096 + i] = t[1536 + i] - t[2080 + i];
  v[132] = v[129] - v[95];
  for (int i = 0; i < 8; ++i) t[2112 + i] = t[2064 + i] - t[1520 + i];
  v[133] = v[128] - v[65];
  for (int i = 0; i < 4; ++i) t[2128 + i] = t[2048 + i] - t[1040 + i];
  for (int i = 0; i < 4; ++i) packed[236 + i] = t[2128 + i];
  v[134] = v[126] - v[55];
  for (int i = 0; i < 4; ++i) t[2144 + i] = t[2016 + i] - t[880 + i];
  for (int i = 0; i < 4; ++i) packed[240 + i] = t[2144 + i];
  v[135] = v[94] - v[85];
  for (int i = 0; i < 8; ++i) t[2160 + i] = t[1504 + i] - t[1360 + i];
  for (int i = 0; i < 8; ++i) packed[244 + i] = t[2160 + i];
  v[136] = v[92] - v[36];
  for (int i = 0; i < 12; ++i) t[2176 + i] = t[1472 + i] - t[576 + i];
  v[137] = v[135] * (0x1.3333333333333p-1);
  for (int i = 0; i < 8; ++i) t[2192 + i] = (0x1.3333333333333p-1) * t[2160 + i];
  v[138] = v[135] * (0x1.83126e978d4fdp-1);
  for (int i = 0; i < 8; ++i) t[2208 + i] = (0x1.83126e978d4fdp-1) * t[2160 + i];
  for (int i = 0; i < 8; ++i) packed[252 + i] = t[2208 + i];
  v[139] = v[135] * (0x1.3333333333333p-2);
  for (int i = 0; i < 8; ++i) t[2224 + i] = (0x1.3333333333333p-2) * t[2160 + i];
  v[140] = v[134] * (-0x1.3333333333333p-1);
  for (int i = 0; i < 4; ++i) t[2240 + i] = (-0x1.3333333333333p-1) * t[2144 + i];
  v[141] = v[133] * (-0x1.3333333333333p-1);
  for (int i = 0; i < 4; ++i) t[2256 + i] = (-0x1.3333333333333p-1) * t[2128 + i];
  v[142] = v[121] * (-0x1.3333333333333p-2);
  for (int i = 0; i < 4; ++i) t[2272 + i] = (-0x1.3333333333333p-2) * t[1936 + i];
  v[143] = v[121] * (-0x1.0eb851eb851ecp+2);
  for (int i = 0; i < 4; ++i) t[2288 + i] = (-0x1.0eb851eb851ecp+2) * t[1936 + i];
  v[144] = v[121] * (-0x1.6b851eb851eb8p-1);
  for (int i = 0; i < 4; ++i) t[2304 + i] = (-0x1.6b851eb851eb8p-1) * t[1936 + i];
  v[145] = v[121] * (-0x1.6b851eb851eb8p-1);
  for (int i = 0; i < 4; ++i) t[2320 + i] = (-0x1.6b851eb851eb8p-1) * t[1936 + i];
  v[146] = v[121] * (0x1.6b851eb851eb8p-1);
  for (int i = 0; i < 4; ++i) t[2336 + i] = (0x1.6b851eb851eb8p-1) * t[1936 + i];
  v[147] = v[89] * v[138];
  for (int i = 0; i < 12; ++i) t[2352 + i] = v[138] * t[1424 + i] + v[89] * t[2208 + i];
  v[148] = v[19] * v[135];
  for (int i = 0; i < 8; ++i) t[2368 + i] = v[135] * t[304 + i] + v[19] * t[2160 + i];
  v[149] = v[24] * v[135];
  for (int i = 0; i < 8; ++i) t[2384 + i] = v[135] * t[384 + i] + v[24] * t[2160 + i];
  v[150] = v[135] * v[120];
  for (int i = 0; i < 12; ++i) t[2400 + i] = v[120] * t[2160 + i] + v[135] * t[1920 + i];
  v[151] = v[135] * v[40];
  for (int i = 0; i < 8; ++i) t[2416 + i] = v[40] * t[2160 + i] + v[135] * t[640 + i];
  v[152] = v[39] * v[134];
  for (int i = 0; i < 4; ++i) t[2432 + i] = v[134] * t[624 + i] + v[39] * t[2144 + i];
  v[153] = v[23] * v[134];
  for (int i = 0; i < 4; ++i) t[2448 + i] = v[134] * t[368 + i] + v[23] * t[2144 + i];
  for (int i = 0; i < 4; ++i) packed[260 + i] = t[2448 + i];
  v[154] = v[153] * v[153];
  for (int i = 0; i < 4; ++i) t[2464 + i] = v[153] * t[2448 + i] + v[153] * t[2448 + i];
  v[155] = v[153] * v[97];
  for (int i = 0; i < 4; ++i) t[2480 + i] = v[97] * t[2448 + i] + v[153] * t[1552 + i];
  v[156] = v[153] * v[4];
  for (int i = 0; i < 12; ++i) t[2496 + i] = v[4] * t[2448 + i] + v[153] * t[64 + i];
  v[157] = v[39] * v[133];
  for (int i = 0; i < 4; ++i) t[2512 + i] = v[133] * t[624 + i] + v[39] * t[2128 + i];
  v[158] = v[23] * v[133];
  for (int i = 0; i < 4; ++i) t[2528 + i] = v[133] * t[368 + i] + v[23] * t[2128 + i];
  for (int i = 0; i < 4; ++i) packed[264 + i] = t[2528 + i];
  v[159] = v[153] * v[158];
  for (int i = 0; i < 4; ++i) t[2544 + i] = v[158] * t[2448 + i] + v[153] * t[2528 + i];
  v[160] = v[158] * v[158];
  for (int i = 0; i < 4; ++i) t[2560 + i] = v[158] * t[2528 + i] + v[158] * t[2528 + i];
  v[161] = v[158] * v[97];
  for (int i = 0; i < 4; ++i) t[2576 + i] = v[97] * t[2528 + i] + v[158] * t[1552 + i];
  v[162] = v[158] * v[5];
  for (int i = 0; i < 12; ++i) t[2592 + i] = v[5] * t[2528 + i] + v[158] * t[80 + i];
  v[163] = v[158] * (0x1.6b851eb851eb8p-1);
  for (int i = 0; i < 4; ++i) t[2608 + i] = (0x1.6b851eb851eb8p-1) * t[2528 + i];
  v[164] = v[158] * (-0x1.3333333333333p-2);
  for (int i = 0; i < 4; ++i) t[2624 + i] = (-0x1.3333333333333p-2) * t[2528 + i];
  v[165] = v[153] * (0x1.6b851eb851eb8p-1);
  for (int i = 0; i < 4; ++i) t[2640 + i] = (0x1.6b851eb851eb8p-1) * t[2448 + i];
  v[166] = v[153] * (-0x1.3333333333333p-2);
  for (int i = 0; i < 4; ++i) t[2656 + i] = (-0x1.3333333333333p-2) * t[2448 + i];
  v[167] = v[151] * (0x1.4a5d2de3ef5p+13);
  for (int i = 0; i < 8; ++i) t[2672 + i] = (0x1.4a5d2de3ef5p+13) * t[2416 + i];
  v[168] = v[151] * (0x1.16a9264e209ddp+3);
  for (int i = 0; i < 8; ++i) t[2688 + i] = (0x1.16a9264e209ddp+3) * t[2416 + i];
  v[169] = v[151] * (0x1.c7ae147ae147bp+2);
  for (int i = 0; i < 8; ++i) t[2704 + i] = (0x1.c7ae147ae147bp+2) * t[2416 + i];
  v[170] = v[151] * (0x1.a7740da740da7p+9);
  for (int i = 0; i < 8; ++i) t[2720 + i] = (0x1.a7740da740da7p+9) * t[2416 + i];
  v[171] = v[151] * (0x1.c7ae147ae147bp+1);
  for (int i = 0; i < 8; ++i) t[2736 + i] = (0x1.c7ae147ae147bp+1) * t[2416 + i];
  v[172] = v[151] * (-0x1.3333333333333p-1);
  for (int i = 0; i < 8; ++i) t[2752 + i] = (-0x1.3333333333333p-1) * t[2416 + i];
  v[173] = v[151] * (0x1.83126e978d4fdp-1);
  for (int i = 0; i < 8; ++i) t[2768 + i] = (0x1.83126e978d4fdp-1) * t[2416 + i];
  v[174] = v[151] * (-0x1.3333333333333p-2);
  for (int i = 0; i < 8; ++i) t[2784 + i] = (-0x1.3333333333333p-2) * t[2416 + i];
  v[175] = v[149] + v[105];
  for (int i = 0; i < 12; ++i) t[2800 + i] = t[2384 + i] + t[1680 + i];
  for (int i = 0; i < 12; ++i) packed[268 + i] = t[2800 + i];
  v[176] = v[146] + v[111];
  for (int i = 0; i < 4; ++i) t[2816 + i] = t[2336 + i] + t[1776 + i];
  v[177] = v[59] + v[141];
  for (int i = 0; i < 4; ++i) t[2832 + i] = t[944 + i] + t[2256 + i];
  for (int i = 0; i < 4; ++i) packed[280 + i] = t[2832 + i];
  v[178] = v[64] + v[140];
  for (int i = 0; i < 4; ++i) t[2848 + i] = t[1024 + i] + t[2240 + i];
  for (int i = 0; i < 4; ++i) packed[284 + i] = t[2848 + i];
  v[179] = v[66] + v[127];
  for (int i = 0; i < 4; ++i) t[2864 + i] = t[1056 + i] + t[2032 + i];
  for (int i = 0; i < 4; ++i) packed[288 + i] = t[2864 + i];
  v[180] = v[56] + v[125];
  for (int i = 0; i < 4; ++i) t[2880 + i] = t[896 + i] + t[2000 + i];
  for (int i = 0; i < 4; ++i) packed[292 + i] = t[2880 + i];
  v[181] = v[101] + v[98];
  for (int i = 0; i < 4; ++i) t[2896 + i] = t[1616 + i] + t[1568 + i];
  v[182] = v[86] + v[93];
  for (int i = 0; i < 8; ++i) t[2912 + i] = t[1376 + i] + t[1488 + i];
  for (int i = 0; i < 8; ++i) packed[296 + i] = t[2912 + i];
  v[183] = v[182] + v[5];
  for (int i = 0; i < 12; ++i) t[2928 + i] = t[2912 + i] + t[80 + i];
  for (int i = 0; i < 12; ++i) packed[304 + i] = t[2928 + i];
  v[184] = v[61] + v[81];
  for (int i = 0; i < 4; ++i) t[2944 + i] = t[976 + i] + t[1296 + i];
  v[185] = v[182] * v[138];
  for (int i = 0; i < 8; ++i) t[2960 + i] = v[138] * t[2912 + i] + v[182] * t[2208 + i];
  v[186] = v[182] * v[120];
  for (int i = 0; i < 12; ++i) t[2976 + i] = v[120] * t[2912 + i] + v[182] * t[1920 + i];
  v[187] = v[182] * v[40];
  for (int i = 0; i < 8; ++i) t[2992 + i] = v[40] * t[2912 + i] + v[182] * t[640 + i];
  v[188] = v[180] * v[180];
  for (int i = 0; i < 4; ++i) t[3008 + i] = v[180] * t[2880 + i] + v[180] * t[2880 + i];
  v[189] = v[180] * v[179];
  for (int i = 0; i < 4; ++i) t[3024 + i] = v[179] * t[2880 + i] + v[180] * t[2864 + i];
  v[190] = v[180] * v[4];
  for (int i = 0; i < 12; ++i) t[3040 + i] = v[4] * t[2880 + i] + v[180] * t[64 + i];
  v[191] = v[179] * v[179];
  for (int i = 0; i < 4; ++i) t[3056 + i] = v[179] * t[2864 + i] + v[179] * t[2864 + i];
  v[192] = v[179] * v[5];
  for (int i = 0; i < 12; ++i) t[3072 + i] = v[5] * t[2864 + i] + v[179] * t[80 + i];
  v[193] = v[39] * v[178];
  for (int i = 0; i < 4; ++i) t[3088 + i] = v[178] * t[624 + i] + v[39] * t[2848 + i];
  v[194] = v[23] * v[178];
  for (int i = 0; i < 4; ++i) t[3104 + i] = v[178] * t[368 + i] + v[23] * t[2848 + i];
  v[195] = v[39] * v[177];
  for (int i = 0; i < 4; ++i) t[3120 + i] = v[177] * t[624 + i] + v[39] * t[2832 + i];
  v[196] = v[23] * v[177];
  for (int i = 0; i < 4; ++i) t[3136 + i] = v[177] * t[368 + i] + v[23] * t[2832 + i];
  v[197] = v[38] * v[175];
  for (int i = 0; i < 12; ++i) t[3152 + i] = v[175] * t[608 + i] + v[38] * t[2800 + i];
  v[198] = v[25] * v[175];
  for (int i = 0; i < 12; ++i) t[3168 + i] = v[175] * t[400 + i] + v[25] * t[2800 + i];
  v[199] = v[175] * v[5];
  for (int i = 0; i < 12; ++i) t[3184 + i] = v[5] * t[2800 + i] + v[175] * t[80 + i];
  v[200] = v[183] * (0x1.c7ae147ae147bp+2);
  for (int i = 0; i < 12; ++i) t[3200 + i] = (0x1.c7ae147ae147bp+2) * t[2928 + i];
  v[201] = v[183] * (0x1.a7740da740da7p+9);
  for (int i = 0; i < 12; ++i) t[3216 + i] = (0x1.a7740da740da7p+9) * t[2928 + i];
  for (int i = 0; i < 12; ++i) packed[316 + i] = t[3216 + i];
  v[202] = v[183] * (0x1.c7ae147ae147bp+1);
  for (int i = 0; i < 12; ++i) t[3232 + i] = (0x1.c7ae147ae147bp+1) * t[2928 + i];
  v[203] = v[182] * (-0x1.3333333333333p-1);
  for (int i = 0; i < 8; ++i) t[3248 + i] = (-0x1.3333333333333p-1) * t[2912 + i];
  v[204] = v[182] * (0x1.83126e978d4fdp-1);
  for (int i = 0; i < 8; ++i) t[3264 + i] = (0x1.83126e978d4fdp-1) * t[2912 + i];
  for (int i = 0; i < 8; ++i) packed[328 + i] = t[3264 + i];
  v[205] = v[182] * (-0x1.3333333333333p-2);
  for (int i = 0; i < 8; ++i) t[3280 + i] = (-0x1.3333333333333p-2) * t[2912 + i];
  v[206] = v[181] * (-0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[3296 + i] = (-0x1.38e12f95585d1p-17) * t[2896 + i];
  v[207] = v[180] * (-0x1.6b851eb851eb8p-1);
  for (int i = 0; i < 4; ++i) t[3312 + i] = (-0x1.6b851eb851eb8p-1) * t[2880 + i];
  v[208] = v[180] * (0x1.0eb851eb851ecp+2);
  for (int i = 0; i < 4; ++i) t[3328 + i] = (0x1.0eb851eb851ecp+2) * t[2880 + i];
  v[209] = v[179] * (-0x1.6b851eb851eb8p-1);
  for (int i = 0; i < 4; ++i) t[3344 + i] = (-0x1.6b851eb851eb8p-1) * t[2864 + i];
  v[210] = v[179] * (0x1.0eb851eb851ecp+2);
  for (int i = 0; i < 4; ++i) t[3360 + i] = (0x1.0eb851eb851ecp+2) * t[2864 + i];
  v[211] = v[175] * (0x1p+2);
  for (int i = 0; i < 12; ++i) t[3376 + i] = (0x1p+2) * t[2800 + i];
  for (int i = 0; i < 12; ++i) packed[336 + i] = t[3376 + i];
  {
  static constexpr TapeNode n{TapeOp::kNeg, 187, -1, (0x0p+0)};
  v[212] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 212);
  for (int i = 0; i < 8; ++i) t[3392 + i] = d.a * t[2992 + i];
  for (int i = 0; i < 8; ++i) packed[348 + i] = t[3392 + i];
  }
  {
  static constexpr TapeNode n{TapeOp::kNeg, 157, -1, (0x0p+0)};
  v[213] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 213);
  for (int i = 0; i < 4; ++i) t[3408 + i] = d.a * t[2512 + i];
  for (int i = 0; i < 4; ++i) packed[356 + i] = t[3408 + i];
  }
  {
  static constexpr TapeNode n{TapeOp::kNeg, 152, -1, (0x0p+0)};
  v[214] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 214);
  for (int i = 0; i < 4; ++i) t[3424 + i] = d.a * t[2432 + i];
  for (int i = 0; i < 4; ++i) packed[360 + i] = t[3424 + i];
  }
  {
  static constexpr TapeNode n{TapeOp::kNeg, 136, -1, (0x0p+0)};
  v[215] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 215);
  for (int i = 0; i < 12; ++i) t[3440 + i] = d.a * t[2176 + i];
  }
  v[216] = v[214] * v[214];
  for (int i = 0; i < 4; ++i) t[3456 + i] = v[214] * t[3424 + i] + v[214] * t[3424 + i];
  v[217] = v[214] * v[213];
  for (int i = 0; i < 4; ++i) t[3472 + i] = v[213] * t[3424 + i] + v[214] * t[3408 + i];
  v[218] = v[214] * v[100];
  for (int i = 0; i < 4; ++i) t[3488 + i] = v[100] * t[3424 + i] + v[214] * t[1600 + i];
  v[219] = v[214] * v[4];
  for (int i = 0; i < 12; ++i) t[3504 + i] = v[4] * t[3424 + i] + v[214] * t[64 + i];
  v[220] = v[213] * v[213];
  for (int i = 0; i < 4; ++i) t[3520 + i] = v[213] * t[3408 + i] + v[213] * t[3408 + i];
  v[221] = v[213] * v[100];
  for (int i = 0; i < 4; ++i) t[3536 + i] = v[100] * t[3408 + i] + v[213] * t[1600 + i];
  v[222] = v[213] * v[5];
  for (int i = 0; i < 12; ++i) t[3552 + i] = v[5] * t[3408 + i] + v[213] * t[80 + i];
  v[223] = v[19] * v[212];
  for (int i = 0; i < 8; ++i) t[3568 + i] = v[212] * t[304 + i] + v[19] * t[3392 + i];
  v[224] = v[24] * v[212];
  for (int i = 0; i < 8; ++i) t[3584 + i] = v[212] * t[384 + i] + v[24] * t[3392 + i];
  v[225] = v[183] * v[211];
  for (int i = 0; i < 12; ++i) t[3600 + i] = v[211] * t[2928 + i] + v[183] * t[3376 + i];
  v[226] = v[135] * v[204];
  for (int i = 0; i < 8; ++i) t[3616 + i] = v[204] * t[2160 + i] + v[135] * t[3264 + i];
  v[227] = v[89] * v[204];
  for (int i = 0; i < 12; ++i) t[3632 + i] = v[204] * t[1424 + i] + v[89] * t[3264 + i];
  v[228] = v[175] * v[201];
  for (int i = 0; i < 12; ++i) t[3648 + i] = v[201] * t[2800 + i] + v[175] * t[3216 + i];
  v[229] = v[221] + v[161];
  for (int i = 0; i < 4; ++i) t[3664 + i] = t[3536 + i] + t[2576 + i];
  v[230] = v[220] + v[160];
  for (int i = 0; i < 4; ++i) t[3680 + i] = t[3520 + i] + t[2560 + i];
  v[231] = v[230] + v[191];
  for (int i = 0; i < 4; ++i) t[3696 + i] = t[3680 + i] + t[3056 + i];
  v[232] = v[218] + v[155];
  for (int i = 0; i < 4; ++i) t[3712 + i] = t[3488 + i] + t[2480 + i];
  v[233] = v[217] + v[159];
  for (int i = 0; i < 4; ++i) t[3728 + i] = t[3472 + i] + t[2544 + i];
  v[234] = v[233] + v[189];
  for (int i = 0; i < 4; ++i) t[3744 + i] = t[3728 + i] + t[3024 + i];
  v[235] = v[216] + v[154];
  for (int i = 0; i < 4; ++i) t[3760 + i] = t[3456 + i] + t[2464 + i];
  v[236] = v[235] + v[188];
  for (int i = 0; i < 4; ++i) t[3776 + i] = t[3760 + i] + t[3008 + i];
  v[237] = v[196] + v[210];
  for (int i = 0; i < 4; ++i) t[3792 + i] = t[3136 + i] + t[3360 + i];
  v[238] = v[237] + v[164];
  for (int i = 0; i < 4; ++i) t[3808 + i] = t[3792 + i] + t[2624 + i];
  v[239] = v[194] + v[208];
  for (int i = 0; i < 4; ++i) t[3824 + i] = t[3104 + i] + t[3328 + i];
  v[240] = v[239] + v[166];
  for (int i = 0; i < 4; ++i) t[3840 + i] = t[3824 + i] + t[2656 + i];
  v[241] = v[236] * (-0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[3856 + i] = (-0x1.38e12f95585d1p-17) * t[3776 + i];
  v[242] = v[234] * (-0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[3872 + i] = (-0x1.38e12f95585d1p-17) * t[3744 + i];
  v[243] = v[232] * (-0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[3888 + i] = (-0x1.38e12f95585d1p-17) * t[3712 + i];
  v[244] = v[231] * (-0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[3904 + i] = (-0x1.38e12f95585d1p-17) * t[3696 + i];
  v[245] = v[229] * (-0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[3920 + i] = (-0x1.38e12f95585d1p-17) * t[3664 + i];
  v[246] = v[214] * (-0x1.0eb851eb851ecp+2);
  for (int i = 0; i < 4; ++i) t[3936 + i] = (-0x1.0eb851eb851ecp+2) * t[3424 + i];
  v[247] = v[214] * (0x1.3333333333333p-2);
  for (int i = 0; i < 4; ++i) t[3952 + i] = (0x1.3333333333333p-2) * t[3424 + i];
  v[248] = v[213] * (-0x1.0eb851eb851ecp+2);
  for (int i = 0; i < 4; ++i) t[3968 + i] = (-0x1.0eb851eb851ecp+2) * t[3408 + i];
  v[249] = v[213] * (0x1.3333333333333p-2);
  for (int i = 0; i < 4; ++i) t[3984 + i] = (0x1.3333333333333p-2) * t[3408 + i];
  v[250] = v[212] * (0x1.3333333333333p-1);
  for (int i = 0; i < 8; ++i) t[4000 + i] = (0x1.3333333333333p-1) * t[3392 + i];
  v[251] = v[212] * (0x1.83126e978d4fdp-1);
  for (int i = 0; i < 8; ++i) t[4016 + i] = (0x1.83126e978d4fdp-1) * t[3392 + i];
  v[252] = v[212] * (0x1.3333333333333p-2);
  for (int i = 0; i < 8; ++i) t[4032 + i] = (0x1.3333333333333p-2) * t[3392 + i];
  v[253] = v[195] + v[249];
  for (int i = 0; i < 4; ++i) t[4048 + i] = t[3120 + i] + t[3984 + i];
  v[254] = v[253] + v[209];
  for (int i = 0; i < 4; ++i) t[4064 + i] = t[4048 + i] + t[3344 + i];
  v[255] = v[163] + v[248];
  for (int i = 0; i < 4; ++i) t[4080 + i] = t[2608 + i] + t[3968 + i];
  v[256] = v[193] + v[247];
  for (int i = 0; i < 4; ++i) t[4096 + i] = t[3088 + i] + t[3952 + i];
  v[257] = v[256] + v[207];
  for (int i = 0; i < 4; ++i) t[4112 + i] = t[4096 + i] + t[3312 + i];
  v[258] = v[165] + v[246];
  for (int i = 0; i < 4; ++i) t[4128 + i] = t[2640 + i] + t[3936 + i];
  v[259] = v[59] + v[244];
  for (int i = 0; i < 4; ++i) t[4144 + i] = t[944 + i] + t[3904 + i];
  v[260] = v[64] + v[242];
  for (int i = 0; i < 4; ++i) t[4160 + i] = t[1024 + i] + t[3872 + i];
  v[261] = v[225] - v[228];
  for (int i = 0; i < 12; ++i) t[4176 + i] = t[3600 + i] - t[3648 + i];
  v[262] = v[227] - v[186];
  for (int i = 0; i < 12; ++i) t[4192 + i] = t[3632 + i] - t[2976 + i];
  v[263] = v[185] - v[226];
  for (int i = 0; i < 8; ++i) t[4208 + i] = t[2960 + i] - t[3616 + i];
  v[264] = v[183] - v[4];
  for (int i = 0; i < 12; ++i) t[4224 + i] = t[2928 + i] - t[64 + i];
  for (int i = 0; i < 12; ++i) packed[364 + i] = t[4224 + i];
  v[265] = v[150] - v[147];
  for (int i = 0; i < 12; ++i) t[4240 + i] = t[2400 + i] - t[2352 + i];
  v[266] = v[106] - v[148];
  for (int i = 0; i < 12; ++i) t[4256 + i] = t[1696 + i] - t[2368 + i];
  for (int i = 0; i < 12; ++i) packed[376 + i] = t[4256 + i];
  v[267] = v[38] * v[266];
  for (int i = 0; i < 12; ++i) t[4272 + i] = v[266] * t[608 + i] + v[38] * t[4256 + i];
  v[268] = v[25] * v[266];
  for (int i = 0; i < 12; ++i) t[4288 + i] = v[266] * t[400 + i] + v[25] * t[4256 + i];
  v[269] = v[266] * v[201];
  for (int i = 0; i < 12; ++i) t[4304 + i] = v[201] * t[4256 + i] + v[266] * t[3216 + i];
  v[270] = v[266] * v[211];
  for (int i = 0; i < 12; ++i) t[4320 + i] = v[211] * t[4256 + i] + v[266] * t[3376 + i];
  v[271] = v[266] * v[5];
  for (int i = 0; i < 12; ++i) t[4336 + i] = v[5] * t[4256 + i] + v[266] * t[80 + i];
  v[272] = v[266] * (-0x1.c7ae147ae147bp+2);
  for (int i = 0; i < 12; ++i) t[4352 + i] = (-0x1.c7ae147ae147bp+2) * t[4256 + i];
  v[273] = v[266] * (0x1.a7740da740da7p+9);
  for (int i = 0; i < 12; ++i) t[4368 + i] = (0x1.a7740da740da7p+9) * t[4256 + i];
  for (int i = 0; i < 12; ++i) packed[388 + i] = t[4368 + i];
  v[274] = v[266] * (-0x1.c7ae147ae147bp+1);
  for (int i = 0; i < 12; ++i) t[4384 + i] = (-0x1.c7ae147ae147bp+1) * t[4256 + i];
  v[275] = v[264] * (0x1.4a5d2de3ef5p+13);
  for (int i = 0; i < 12; ++i) t[4400 + i] = (0x1.4a5d2de3ef5p+13) * t[4224 + i];
  for (int i = 0; i < 12; ++i) packed[400 + i] = t[4400 + i];
  v[276] = v[264] * (0x1.16a9264e209ddp+3);
  for (int i = 0; i < 12; ++i) t[4416 + i] = (0x1.16a9264e209ddp+3) * t[4224 + i];
  v[277] = v[224] + v[271];
  for (int i = 0; i < 12; ++i) t[4432 + i] = t[3584 + i] + t[4336 + i];
  for (int i = 0; i < 12; ++i) packed[412 + i] = t[4432 + i];
  v[278] = v[198] + v[267];
  for (int i = 0; i < 12; ++i) t[4448 + i] = t[3168 + i] + t[4272 + i];
  for (int i = 0; i < 12; ++i) packed[424 + i] = t[4448 + i];
  v[279] = v[265] + v[173];
  for (int i = 0; i < 12; ++i) t[4464 + i] = t[4240 + i] + t[2768 + i];
  v[280] = v[262] + v[251];
  for (int i = 0; i < 12; ++i) t[4480 + i] = t[4192 + i] + t[4016 + i];
  v[281] = v[278] * v[275];
  for (int i = 0; i < 12; ++i) t[4496 + i] = v[275] * t[4448 + i] + v[278] * t[4400 + i];
  v[282] = v[278] * v[41];
  for (int i = 0; i < 12; ++i) t[4512 + i] = v[41] * t[4448 + i] + v[278] * t[656 + i];
  v[283] = v[38] * v[277];
  for (int i = 0; i < 12; ++i) t[4528 + i] = v[277] * t[608 + i] + v[38] * t[4432 + i];
  v[284] = v[25] * v[277];
  for (int i = 0; i < 12; ++i) t[4544 + i] = v[277] * t[400 + i] + v[25] * t[4432 + i];
  v[285] = v[183] * v[273];
  for (int i = 0; i < 12; ++i) t[4560 + i] = v[273] * t[2928 + i] + v[183] * t[4368 + i];
  v[286] = v[175] * v[273];
  for (int i = 0; i < 12; ++i) t[4576 + i] = v[273] * t[2800 + i] + v[175] * t[4368 + i];
  v[287] = v[241] + (0x1.a48ad0369d039p+17);
  for (int i = 0; i < 4; ++i) t[4592 + i] = t[3856 + i];
  v[288] = v[121] + (0x1.030d6872b020cp+11);
  for (int i = 0; i < 4; ++i) t[4608 + i] = t[1936 + i];
  for (int i = 0; i < 4; ++i) packed[436 + i] = t[4608 + i];
  v[289] = v[104] + (0x1.81d79374bc6a9p+13);
  for (int i = 0; i < 4; ++i) t[4624 + i] = t[1664 + i];
  for (int i = 0; i < 4; ++i) packed[440 + i] = t[4624 + i];
  v[290] = v[69] + (0x1.6ae147ae147adp+2);
  for (int i = 0; i < 4; ++i) t[4640 + i] = t[1104 + i];
  v[291] = v[290] + (0x1.b3p+10);
  for (int i = 0; i < 4; ++i) t[4656 + i] = t[4640 + i];
  v[292] = v[291] + (0x1.b5d5c28f5c28fp+9);
  for (int i = 0; i < 4; ++i) t[4672 + i] = t[4656 + i];
  for (int i = 0; i < 4; ++i) packed[444 + i] = t[4672 + i];
  v[293] = v[292] * v[214];
  for (int i = 0; i < 4; ++i) t[4688 + i] = v[214] * t[4672 + i] + v[292] * t[3424 + i];
  v[294] = v[292] * v[153];
  for (int i = 0; i < 4; ++i) t[4704 + i] = v[153] * t[4672 + i] + v[292] * t[2448 + i];
  v[295] = v[292] * v[213];
  for (int i = 0; i < 4; ++i) t[4720 + i] = v[213] * t[4672 + i] + v[292] * t[3408 + i];
  v[296] = v[292] * v[158];
  for (int i = 0; i < 4; ++i) t[4736 + i] = v[158] * t[4672 + i] + v[292] * t[2528 + i];
  v[297] = v[292] * v[100];
  for (int i = 0; i < 4; ++i) t[4752 + i] = v[100] * t[4672 + i] + v[292] * t[1600 + i];
  v[298] = v[292] * v[97];
  for (int i = 0; i < 4; ++i) t[4768 + i] = v[97] * t[4672 + i] + v[292] * t[1552 + i];
  v[299] = v[292] * v[292];
  for (int i = 0; i < 4; ++i) t[4784 + i] = v[292] * t[4672 + i] + v[292] * t[4672 + i];
  v[300] = v[292] * v[289];
  for (int i = 0; i < 4; ++i) t[4800 + i] = v[289] * t[4672 + i] + v[292] * t[4624 + i];
  v[301] = v[292] * v[288];
  for (int i = 0; i < 4; ++i) t[4816 + i] = v[288] * t[4672 + i] + v[292] * t[4608 + i];
  v[302] = v[292] * v[292];
  for (int i = 0; i < 4; ++i) t[4832 + i] = v[292] * t[4672 + i] + v[292] * t[4672 + i];
  v[303] = v[71] * v[292];
  for (int i = 0; i < 8; ++i) t[4848 + i] = v[292] * t[1136 + i] + v[71] * t[4672 + i];
  v[304] = v[91] * v[292];
  for (int i = 0; i < 8; ++i) t[4864 + i] = v[292] * t[1456 + i] + v[91] * t[4672 + i];
  v[305] = v[289] * v[214];
  for (int i = 0; i < 4; ++i) t[4880 + i] = v[214] * t[4624 + i] + v[289] * t[3424 + i];
  v[306] = v[289] * v[180];
  for (int i = 0; i < 4; ++i) t[4896 + i] = v[180] * t[4624 + i] + v[289] * t[2880 + i];
  v[307] = v[289] * v[213];
  for (int i = 0; i < 4; ++i) t[4912 + i] = v[213] * t[4624 + i] + v[289] * t[3408 + i];
  v[308] = v[289] * v[179];
  for (int i = 0; i < 4; ++i) t[4928 + i] = v[179] * t[4624 + i] + v[289] * t[2864 + i];
  v[309] = v[289] * v[100];
  for (int i = 0; i < 4; ++i) t[4944 + i] = v[100] * t[4624 + i] + v[289] * t[1600 + i];
  v[310] = v[289] * v[289];
  for (int i = 0; i < 4; ++i) t[4960 + i] = v[289] * t[4624 + i] + v[289] * t[4624 + i];
  v[311] = v[289] * v[288];
  for (int i = 0; i < 4; ++i) t[4976 + i] = v[288] * t[4624 + i] + v[289] * t[4608 + i];
  v[312] = v[289] * v[289];
  for (int i = 0; i < 4; ++i) t[4992 + i] = v[289] * t[4624 + i] + v[289] * t[4624 + i];
  v[313] = v[71] * v[289];
  for (int i = 0; i < 8; ++i) t[5008 + i] = v[289] * t[1136 + i] + v[71] * t[4624 + i];
  v[314] = v[70] * v[289];
  for (int i = 0; i < 12; ++i) t[5024 + i] = v[289] * t[1120 + i] + v[70] * t[4624 + i];
  v[315] = v[288] * v[153];
  for (int i = 0; i < 4; ++i) t[5040 + i] = v[153] * t[4608 + i] + v[288] * t[2448 + i];
  v[316] = v[288] * v[180];
  for (int i = 0; i < 4; ++i) t[5056 + i] = v[180] * t[4608 + i] + v[288] * t[2880 + i];
  v[317] = v[288] * v[158];
  for (int i = 0; i < 4; ++i) t[5072 + i] = v[158] * t[4608 + i] + v[288] * t[2528 + i];
  v[318] = v[288] * v[179];
  for (int i = 0; i < 4; ++i) t[5088 + i] = v[179] * t[4608 + i] + v[288] * t[2864 + i];
  v[319] = v[288] * v[97];
  for (int i = 0; i < 4; ++i) t[5104 + i] = v[97] * t[4608 + i] + v[288] * t[1552 + i];
  v[320] = v[288] * v[288];
  for (int i = 0; i < 4; ++i) t[5120 + i] = v[288] * t[4608 + i] + v[288] * t[4608 + i];
  v[321] = v[288] * v[288];
  for (int i = 0; i < 4; ++i) t[5136 + i] = v[288] * t[4608 + i] + v[288] * t[4608 + i];
  v[322] = v[91] * v[288];
  for (int i = 0; i < 8; ++i) t[5152 + i] = v[288] * t[1456 + i] + v[91] * t[4608 + i];
  v[323] = v[70] * v[288];
  for (int i = 0; i < 12; ++i) t[5168 + i] = v[288] * t[1120 + i] + v[70] * t[4608 + i];
  v[324] = v[323] - v[303];
  for (int i = 0; i < 12; ++i) t[5184 + i] = t[5168 + i] - t[4848 + i];
  v[325] = v[313] - v[322];
  for (int i = 0; i < 8; ++i) t[5200 + i] = t[5008 + i] - t[5152 + i];
  v[326] = v[319] - v[309];
  for (int i = 0; i < 4; ++i) t[5216 + i] = t[5104 + i] - t[4944 + i];
  v[327] = v[295] - v[318];
  for (int i = 0; i < 4; ++i) t[5232 + i] = t[4720 + i] - t[5088 + i];
  v[328] = v[317] - v[307];
  for (int i = 0; i < 4; ++i) t[5248 + i] = t[5072 + i] - t[4912 + i];
  v[329] = v[293] - v[316];
  for (int i = 0; i < 4; ++i) t[5264 + i] = t[4688 + i] - t[5056 + i];
  v[330] = v[315] - v[305];
  for (int i = 0; i < 4; ++i) t[5280 + i] = t[5040 + i] - t[4880 + i];
  v[331] = v[304] - v[314];
  for (int i = 0; i < 12; ++i) t[5296 + i] = t[4864 + i] - t[5024 + i];
  v[332] = v[308] - v[296];
  for (int i = 0; i < 4; ++i) t[5312 + i] = t[4928 + i] - t[4736 + i];
  v[333] = v[306] - v[294];
  for (int i = 0; i < 4; ++i) t[5328 + i] = t[4896 + i] - t[4704 + i];
  v[334] = v[286] - v[270];
  for (int i = 0; i < 12; ++i) t[5344 + i] = t[4576 + i] - t[4320 + i];
  v[335] = v[269] - v[285];
  for (int i = 0; i < 12; ++i) t[5360 + i] = t[4304 + i] - t[4560 + i];
  v[336] = v[268] - v[197];
  for (int i = 0; i < 12; ++i) t[5376 + i] = t[4288 + i] - t[3152 + i];
  for (int i = 0; i < 12; ++i) packed[448 + i] = t[5376 + i];
  v[337] = v[336] * (0x1.4a5d2de3ef5p+13);
  for (int i = 0; i < 12; ++i) t[5392 + i] = (0x1.4a5d2de3ef5p+13) * t[5376 + i];
  for (int i = 0; i < 12; ++i) packed[460 + i] = t[5392 + i];
  v[338] = v[336] * (-0x1.16a9264e209ddp+3);
  for (int i = 0; i < 12; ++i) t[5408 + i] = (-0x1.16a9264e209ddp+3) * t[5376 + i];
  v[339] = v[333] * (-0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[5424 + i] = (-0x1.38e12f95585d1p-17) * t[5328 + i];
  v[340] = v[332] * (-0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[5440 + i] = (-0x1.38e12f95585d1p-17) * t[5312 + i];
  v[341] = v[330] * (-0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[5456 + i] = (-0x1.38e12f95585d1p-17) * t[5280 + i];
  v[342] = v[329] * (-0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[5472 + i] = (-0x1.38e12f95585d1p-17) * t[5264 + i];
  v[343] = v[328] * (-0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[5488 + i] = (-0x1.38e12f95585d1p-17) * t[5248 + i];
  v[344] = v[327] * (-0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[5504 + i] = (-0x1.38e12f95585d1p-17) * t[5232 + i];
  v[345] = v[326] * (-0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[5520 + i] = (-0x1.38e12f95585d1p-17) * t[5216 + i];
  v[346] = v[311] * (0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[5536 + i] = (0x1.38e12f95585d1p-17) * t[4976 + i];
  v[347] = v[301] * (0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[5552 + i] = (0x1.38e12f95585d1p-17) * t[4816 + i];
  v[348] = v[300] * (0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[5568 + i] = (0x1.38e12f95585d1p-17) * t[4800 + i];
  v[349] = v[297] * (-0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[5584 + i] = (-0x1.38e12f95585d1p-17) * t[4752 + i];
  v[350] = v[291] * (-0x1.3333333333333p-2);
  for (int i = 0; i < 4; ++i) t[5600 + i] = (-0x1.3333333333333p-2) * t[4656 + i];
  v[351] = v[291] * (-0x1.3333333333333p-2);
  for (int i = 0; i < 4; ++i) t[5616 + i] = (-0x1.3333333333333p-2) * t[4656 + i];
  v[352] = v[291] * (-0x1.0eb851eb851ecp+2);
  for (int i = 0; i < 4; ++i) t[5632 + i] = (-0x1.0eb851eb851ecp+2) * t[4656 + i];
  v[353] = v[291] * (-0x1.6b851eb851eb8p-1);
  for (int i = 0; i < 4; ++i) t[5648 + i] = (-0x1.6b851eb851eb8p-1) * t[4656 + i];
  v[354] = v[291] * (0x1.3333333333333p-2);
  for (int i = 0; i < 4; ++i) t[5664 + i] = (0x1.3333333333333p-2) * t[4656 + i];
  v[355] = v[278] * (0x1.f48p+11);
  for (int i = 0; i < 12; ++i) t[5680 + i] = (0x1.f48p+11) * t[4448 + i];
  for (int i = 0; i < 12; ++i) packed[472 + i] = t[5680 + i];
  v[356] = v[277] * (0x1p+2);
  for (int i = 0; i < 12; ++i) t[5696 + i] = (0x1p+2) * t[4432 + i];
  v[357] = v[335] + v[356];
  for (int i = 0; i < 12; ++i) t[5712 + i] = t[5360 + i] + t[5696 + i];
  v[358] = v[176] + v[354];
  for (int i = 0; i < 4; ++i) t[5728 + i] = t[2816 + i] + t[5664 + i];
  v[359] = v[254] + v[344];
  for (int i = 0; i < 4; ++i) t[5744 + i] = t[4064 + i] + t[5504 + i];
  v[360] = v[255] + v[343];
  for (int i = 0; i < 4; ++i) t[5760 + i] = t[4080 + i] + t[5488 + i];
  v[361] = v[257] + v[342];
  for (int i = 0; i < 4; ++i) t[5776 + i] = t[4112 + i] + t[5472 + i];
  v[362] = v[258] + v[341];
  for (int i = 0; i < 4; ++i) t[5792 + i] = t[4128 + i] + t[5456 + i];
  v[363] = v[238] + v[340];
  for (int i = 0; i < 4; ++i) t[5808 + i] = t[3808 + i] + t[5440 + i];
  for (int i = 0; i < 4; ++i) packed[484 + i] = t[5808 + i];
  v[364] = v[240] + v[339];
  for (int i = 0; i < 4; ++i) t[5824 + i] = t[3840 + i] + t[5424 + i];
  for (int i = 0; i < 4; ++i) packed[488 + i] = t[5824 + i];
  v[365] = v[334] + v[170];
  for (int i = 0; i < 12; ++i) t[5840 + i] = t[5344 + i] + t[2720 + i];
  v[366] = v[331] + v[102];
  for (int i = 0; i < 12; ++i) t[5856 + i] = t[5296 + i] + t[1632 + i];
  v[367] = v[366] + v[222];
  for (int i = 0; i < 12; ++i) t[5872 + i] = t[5856 + i] + t[3552 + i];
  v[368] = v[367] + v[219];
  for (int i = 0; i < 12; ++i) t[5888 + i] = t[5872 + i] + t[3504 + i];
  v[369] = v[325] + v[192];
  for (int i = 0; i < 12; ++i) t[5904 + i] = t[5200 + i] + t[3072 + i];
  v[370] = v[369] + v[190];
  for (int i = 0; i < 12; ++i) t[5920 + i] = t[5904 + i] + t[3040 + i];
  v[371] = v[324] + v[99];
  for (int i = 0; i < 12; ++i) t[5936 + i] = t[5184 + i] + t[1584 + i];
  v[372] = v[371] + v[162];
  for (int i = 0; i < 12; ++i) t[5952 + i] = t[5936 + i] + t[2592 + i];
  v[373] = v[372] + v[156];
  for (int i = 0; i < 12; ++i) t[5968 + i] = t[5952 + i] + t[2496 + i];
  v[374] = v[321] + v[312];
  for (int i = 0; i < 4; ++i) t[5984 + i] = t[5136 + i] + t[4992 + i];
  v[375] = v[374] + v[302];
  for (int i = 0; i < 4; ++i) t[6000 + i] = t[5984 + i] + t[4832 + i];
  v[376] = v[264] * v[355];
  for (int i = 0; i < 12; ++i) t[6016 + i] = v[355] * t[4224 + i] + v[264] * t[5680 + i];
  v[377] = v[336] * v[355];
  for (int i = 0; i < 12; ++i) t[6032 + i] = v[355] * t[5376 + i] + v[336] * t[5680 + i];
  v[378] = v[264] * v[337];
  for (int i = 0; i < 12; ++i) t[6048 + i] = v[337] * t[4224 + i] + v[264] * t[5392 + i];
  v[379] = v[278] * v[337];
  for (int i = 0; i < 12; ++i) t[6064 + i] = v[337] * t[4448 + i] + v[278] * t[5392 + i];
  v[380] = v[336] * v[275];
  for (int i = 0; i < 12; ++i) t[6080 + i] = v[275] * t[5376 + i] + v[336] * t[4400 + i];
  v[381] = v[336] * v[41];
  for (int i = 0; i < 12; ++i) t[6096 + i] = v[41] * t[5376 + i] + v[336] * t[656 + i];
  v[382] = v[380] - v[378];
  for (int i = 0; i < 12; ++i) t[6112 + i] = t[6080 + i] - t[6048 + i];
  v[383] = v[379] - v[377];
  for (int i = 0; i < 12; ++i) t[6128 + i] = t[6064 + i] - t[6032 + i];
  v[384] = v[376] - v[281];
  for (int i = 0; i < 12; ++i) t[6144 + i] = t[6016 + i] - t[4496 + i];
  v[385] = v[299] - v[375];
  for (int i = 0; i < 4; ++i) t[6160 + i] = t[4784 + i] - t[6000 + i];
  v[386] = v[310] - v[375];
  for (int i = 0; i < 4; ++i) t[6176 + i] = t[4960 + i] - t[6000 + i];
  v[387] = v[320] - v[375];
  for (int i = 0; i < 4; ++i) t[6192 + i] = t[5120 + i] - t[6000 + i];
  v[388] = v[387] * (0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[6208 + i] = (0x1.38e12f95585d1p-17) * t[6192 + i];
  v[389] = v[386] * (0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[6224 + i] = (0x1.38e12f95585d1p-17) * t[6176 + i];
  v[390] = v[385] * (0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[6240 + i] = (0x1.38e12f95585d1p-17) * t[6160 + i];
  v[391] = v[373] * (-0x1.38e12f95585d1p-17);
  for (int i = 0; i < 12; ++i) t[6256 + i] = (-0x1.38e12f95585d1p-17) * t[5968 + i];
  for (int i = 0; i < 12; ++i) packed[492 + i] = t[6256 + i];
  v[392] = v[370] * (-0x1.38e12f95585d1p-17);
  for (int i = 0; i < 12; ++i) t[6272 + i] = (-0x1.38e12f95585d1p-17) * t[5920 + i];
  for (int i = 0; i < 12; ++i) packed[504 + i] = t[6272 + i];
  v[393] = v[368] * (-0x1.38e12f95585d1p-17);
  for (int i = 0; i < 12; ++i) t[6288 + i] = (-0x1.38e12f95585d1p-17) * t[5888 + i];
  for (int i = 0; i < 12; ++i) packed[516 + i] = t[6288 + i];
  v[394] = v[358] * (0x1p+1);
  for (int i = 0; i < 4; ++i) t[6304 + i] = (0x1p+1) * t[5728 + i];
  v[395] = v[91] * v[393];
  for (int i = 0; i < 12; ++i) t[6320 + i] = v[393] * t[1456 + i] + v[91] * t[6288 + i];
  v[396] = v[70] * v[393];
  for (int i = 0; i < 12; ++i) t[6336 + i] = v[393] * t[1120 + i] + v[70] * t[6288 + i];
  v[397] = v[71] * v[392];
  for (int i = 0; i < 12; ++i) t[6352 + i] = v[392] * t[1136 + i] + v[71] * t[6272 + i];
  v[398] = v[91] * v[392];
  for (int i = 0; i < 12; ++i) t[6368 + i] = v[392] * t[1456 + i] + v[91] * t[6272 + i];
  v[399] = v[71] * v[391];
  for (int i = 0; i < 12; ++i) t[6384 + i] = v[391] * t[1136 + i] + v[71] * t[6256 + i];
  v[400] = v[70] * v[391];
  for (int i = 0; i < 12; ++i) t[6400 + i] = v[391] * t[1120 + i] + v[70] * t[6256 + i];
  v[401] = v[393] + v[76];
  for (int i = 0; i < 12; ++i) t[6416 + i] = t[6288 + i] + t[1216 + i];
  v[402] = v[401] + v[117];
  for (int i = 0; i < 12; ++i) t[6432 + i] = t[6416 + i] + t[1872 + i];
  for (int i = 0; i < 12; ++i) packed[528 + i] = t[6432 + i];
  v[403] = v[392] + v[116];
  for (int i = 0; i < 12; ++i) t[6448 + i] = t[6272 + i] + t[1856 + i];
  v[404] = v[403] + v[72];
  for (int i = 0; i < 12; ++i) t[6464 + i] = t[6448 + i] + t[1152 + i];
  for (int i = 0; i < 12; ++i) packed[540 + i] = t[6464 + i];
  v[405] = v[391] + v[73];
  for (int i = 0; i < 12; ++i) t[6480 + i] = t[6256 + i] + t[1168 + i];
  v[406] = v[405] + v[75];
  for (int i = 0; i < 12; ++i) t[6496 + i] = t[6480 + i] + t[1200 + i];
  for (int i = 0; i < 12; ++i) packed[552 + i] = t[6496 + i];
  v[407] = v[383] + v[167];
  for (int i = 0; i < 12; ++i) t[6512 + i] = t[6128 + i] + t[2672 + i];
  v[408] = v[39] * v[406];
  for (int i = 0; i < 12; ++i) t[6528 + i] = v[406] * t[624 + i] + v[39] * t[6496 + i];
  v[409] = v[23] * v[406];
  for (int i = 0; i < 12; ++i) t[6544 + i] = v[406] * t[368 + i] + v[23] * t[6496 + i];
  v[410] = v[19] * v[404];
  for (int i = 0; i < 12; ++i) t[6560 + i] = v[404] * t[304 + i] + v[19] * t[6464 + i];
  v[411] = v[24] * v[404];
  for (int i = 0; i < 12; ++i) t[6576 + i] = v[404] * t[384 + i] + v[24] * t[6464 + i];
  v[412] = v[182] * v[404];
  for (int i = 0; i < 12; ++i) t[6592 + i] = v[404] * t[2912 + i] + v[182] * t[6464 + i];
  v[413] = v[135] * v[404];
  for (int i = 0; i < 12; ++i) t[6608 + i] = v[404] * t[2160 + i] + v[135] * t[6464 + i];
  v[414] = v[39] * v[402];
  for (int i = 0; i < 12; ++i) t[6624 + i] = v[402] * t[624 + i] + v[39] * t[6432 + i];
  v[415] = v[23] * v[402];
  for (int i = 0; i < 12; ++i) t[6640 + i] = v[402] * t[368 + i] + v[23] * t[6432 + i];
  v[416] = v[409] - v[414];
  for (int i = 0; i < 12; ++i) t[6656 + i] = t[6544 + i] - t[6624 + i];
  for (int i = 0; i < 12; ++i) packed[564 + i] = t[6656 + i];
  v[417] = v[398] - v[400];
  for (int i = 0; i < 12; ++i) t[6672 + i] = t[6368 + i] - t[6400 + i];
  v[418] = v[399] - v[395];
  for (int i = 0; i < 12; ++i) t[6688 + i] = t[6384 + i] - t[6320 + i];
  v[419] = v[396] - v[397];
  for (int i = 0; i < 12; ++i) t[6704 + i] = t[6336 + i] - t[6352 + i];
  v[420] = v[416] + v[203];
  for (int i = 0; i < 12; ++i) t[6720 + i] = t[6656 + i] + t[3248 + i];
  for (int i = 0; i < 12; ++i) packed[576 + i] = t[6720 + i];
  v[421] = v[416] + v[205];
  for (int i = 0; i < 12; ++i) t[6736 + i] = t[6656 + i] + t[3280 + i];
  for (int i = 0; i < 12; ++i) packed[588 + i] = t[6736 + i];
  v[422] = v[415] + v[408];
  for (int i = 0; i < 12; ++i) t[6752 + i] = t[6640 + i] + t[6528 + i];
  for (int i = 0; i < 12; ++i) packed[600 + i] = t[6752 + i];
  v[423] = v[422] + v[137];
  for (int i = 0; i < 12; ++i) t[6768 + i] = t[6752 + i] + t[2192 + i];
  v[424] = v[423] + v[272];
  for (int i = 0; i < 12; ++i) t[6784 + i] = t[6768 + i] + t[4352 + i];
  v[425] = v[424] + v[338];
  for (int i = 0; i < 12; ++i) t[6800 + i] = t[6784 + i] + t[5408 + i];
  for (int i = 0; i < 12; ++i) packed[612 + i] = t[6800 + i];
  v[426] = v[423] + v[274];
  for (int i = 0; i < 12; ++i) t[6816 + i] = t[6768 + i] + t[4384 + i];
  for (int i = 0; i < 12; ++i) packed[624 + i] = t[6816 + i];
  v[427] = v[422] + v[139];
  for (int i = 0; i < 12; ++i) t[6832 + i] = t[6752 + i] + t[2224 + i];
  for (int i = 0; i < 12; ++i) packed[636 + i] = t[6832 + i];
  v[428] = v[135] * v[427];
  for (int i = 0; i < 12; ++i) t[6848 + i] = v[427] * t[2160 + i] + v[135] * t[6832 + i];
  v[429] = v[89] * v[427];
  for (int i = 0; i < 12; ++i) t[6864 + i] = v[427] * t[1424 + i] + v[89] * t[6832 + i];
  v[430] = v[175] * v[426];
  for (int i = 0; i < 12; ++i) t[6880 + i] = v[426] * t[2800 + i] + v[175] * t[6816 + i];
  v[431] = v[266] * v[426];
  for (int i = 0; i < 12; ++i) t[6896 + i] = v[426] * t[4256 + i] + v[266] * t[6816 + i];
  v[432] = v[278] * v[425];
  for (int i = 0; i < 12; ++i) t[6912 + i] = v[425] * t[4448 + i] + v[278] * t[6800 + i];
  v[433] = v[336] * v[425];
  for (int i = 0; i < 12; ++i) t[6928 + i] = v[425] * t[5376 + i] + v[336] * t[6800 + i];
  v[434] = v[422] * v[40];
  for (int i = 0; i < 12; ++i) t[6944 + i] = v[40] * t[6752 + i] + v[422] * t[640 + i];
  v[435] = v[182] * v[421];
  for (int i = 0; i < 12; ++i) t[6960 + i] = v[421] * t[2912 + i] + v[182] * t[6736 + i];
  v[436] = v[89] * v[421];
  for (int i = 0; i < 12; ++i) t[6976 + i] = v[421] * t[1424 + i] + v[89] * t[6736 + i];
  v[437] = v[19] * v[420];
  for (int i = 0; i < 12; ++i) t[6992 + i] = v[420] * t[304 + i] + v[19] * t[6720 + i];
  v[438] = v[24] * v[420];
  for (int i = 0; i < 12; ++i) t[7008 + i] = v[420] * t[384 + i] + v[24] * t[6720 + i];
  v[439] = v[416] * v[40];
  for (int i = 0; i < 12; ++i) t[7024 + i] = v[40] * t[6656 + i] + v[416] * t[640 + i];
  v[440] = v[411] - v[437];
  for (int i = 0; i < 12; ++i) t[7040 + i] = t[6576 + i] - t[6992 + i];
  for (int i = 0; i < 12; ++i) packed[648 + i] = t[7040 + i];
  v[441] = v[413] - v[436];
  for (int i = 0; i < 12; ++i) t[7056 + i] = t[6608 + i] - t[6976 + i];
  v[442] = v[435] - v[428];
  for (int i = 0; i < 12; ++i) t[7072 + i] = t[6960 + i] - t[6848 + i];
  v[443] = v[429] - v[412];
  for (int i = 0; i < 12; ++i) t[7088 + i] = t[6864 + i] - t[6592 + i];
  v[444] = v[441] + v[439];
  for (int i = 0; i < 12; ++i) t[7104 + i] = t[7056 + i] + t[7024 + i];
  v[445] = v[444] + v[252];
  for (int i = 0; i < 12; ++i) t[7120 + i] = t[7104 + i] + t[4032 + i];
  v[446] = v[440] + v[200];
  for (int i = 0; i < 12; ++i) t[7136 + i] = t[7040 + i] + t[3200 + i];
  for (int i = 0; i < 12; ++i) packed[660 + i] = t[7136 + i];
  v[447] = v[440] + v[202];
  for (int i = 0; i < 12; ++i) t[7152 + i] = t[7040 + i] + t[3232 + i];
  for (int i = 0; i < 12; ++i) packed[672 + i] = t[7152 + i];
  v[448] = v[439] + v[250];
  for (int i = 0; i < 12; ++i) t[7168 + i] = t[7024 + i] + t[4000 + i];
  v[449] = v[438] + v[410];
  for (int i = 0; i < 12; ++i) t[7184 + i] = t[7008 + i] + t[6560 + i];
  for (int i = 0; i < 12; ++i) packed[684 + i] = t[7184 + i];
  v[450] = v[38] * v[449];
  for (int i = 0; i < 12; ++i) t[7200 + i] = v[449] * t[608 + i] + v[38] * t[7184 + i];
  v[451] = v[25] * v[449];
  for (int i = 0; i < 12; ++i) t[7216 + i] = v[449] * t[400 + i] + v[25] * t[7184 + i];
  v[452] = v[183] * v[449];
  for (int i = 0; i < 12; ++i) t[7232 + i] = v[449] * t[2928 + i] + v[183] * t[7184 + i];
  v[453] = v[266] * v[449];
  for (int i = 0; i < 12; ++i) t[7248 + i] = v[449] * t[4256 + i] + v[266] * t[7184 + i];
  v[454] = v[449] * v[5];
  for (int i = 0; i < 12; ++i) t[7264 + i] = v[5] * t[7184 + i] + v[449] * t[80 + i];
  v[455] = v[183] * v[447];
  for (int i = 0; i < 12; ++i) t[7280 + i] = v[447] * t[2928 + i] + v[183] * t[7152 + i];
  v[456] = v[175] * v[447];
  for (int i = 0; i < 12; ++i) t[7296 + i] = v[447] * t[2800 + i] + v[175] * t[7152 + i];
  v[457] = v[38] * v[446];
  for (int i = 0; i < 12; ++i) t[7312 + i] = v[446] * t[608 + i] + v[38] * t[7136 + i];
  v[458] = v[25] * v[446];
  for (int i = 0; i < 12; ++i) t[7328 + i] = v[446] * t[400 + i] + v[25] * t[7136 + i];
  v[459] = v[440] * v[5];
  for (int i = 0; i < 12; ++i) t[7344 + i] = v[5] * t[7040 + i] + v[440] * t[80 + i];
  v[460] = v[445] * (0x1.2e66666666666p+4);
  for (int i = 0; i < 12; ++i) t[7360 + i] = (0x1.2e66666666666p+4) * t[7120 + i];
  v[461] = v[460] * (0x1.3333333333333p-2);
  for (int i = 0; i < 12; ++i) t[7376 + i] = (0x1.3333333333333p-2) * t[7360 + i];
  v[462] = v[442] * (0x1.2e66666666666p+4);
  for (int i = 0; i < 12; ++i) t[7392 + i] = (0x1.2e66666666666p+4) * t[7072 + i];
  v[463] = v[419] * (0x1.9785p+16);
  for (int i = 0; i < 12; ++i) t[7408 + i] = (0x1.9785p+16) * t[6704 + i];
  v[464] = v[418] * (0x1.9785p+16);
  for (int i = 0; i < 12; ++i) t[7424 + i] = (0x1.9785p+16) * t[6688 + i];
  v[465] = v[417] * (0x1.9785p+16);
  for (int i = 0; i < 12; ++i) t[7440 + i] = (0x1.9785p+16) * t[6672 + i];
  v[466] = v[458] - v[450];
  for (int i = 0; i < 12; ++i) t[7456 + i] = t[7328 + i] - t[7200 + i];
  for (int i = 0; i < 12; ++i) packed[696 + i] = t[7456 + i];
  v[467] = v[456] - v[453];
  for (int i = 0; i < 12; ++i) t[7472 + i] = t[7296 + i] - t[7248 + i];
  v[468] = v[431] - v[455];
  for (int i = 0; i < 12; ++i) t[7488 + i] = t[6896 + i] - t[7280 + i];
  v[469] = v[452] - v[430];
  for (int i = 0; i < 12; ++i) t[7504 + i] = t[7232 + i] - t[6880 + i];
  v[470] = v[467] + v[448];
  for (int i = 0; i < 12; ++i) t[7520 + i] = t[7472 + i] + t[7168 + i];
  v[471] = v[466] + v[276];
  for (int i = 0; i < 12; ++i) t[7536 + i] = t[7456 + i] + t[4416 + i];
  for (int i = 0; i < 12; ++i) packed[708 + i] = t[7536 + i];
  v[472] = v[280] + v[461];
  for (int i = 0; i < 12; ++i) t[7552 + i] = t[4480 + i] + t[7376 + i];
  v[473] = v[451] + v[457];
  for (int i = 0; i < 12; ++i) t[7568 + i] = t[7216 + i] + t[7312 + i];
  for (int i = 0; i < 12; ++i) packed[720 + i] = t[7568 + i];
  v[474] = v[264] * v[473];
  for (int i = 0; i < 12; ++i) t[7584 + i] = v[473] * t[4224 + i] + v[264] * t[7568 + i];
  v[475] = v[336] * v[473];
  for (int i = 0; i < 12; ++i) t[7600 + i] = v[473] * t[5376 + i] + v[336] * t[7568 + i];
  v[476] = v[473] * v[41];
  for (int i = 0; i < 12; ++i) t[7616 + i] = v[41] * t[7568 + i] + v[473] * t[656 + i];
  v[477] = v[264] * v[471];
  for (int i = 0; i < 12; ++i) t[7632 + i] = v[471] * t[4224 + i] + v[264] * t[7536 + i];
  v[478] = v[278] * v[471];
  for (int i = 0; i < 12; ++i) t[7648 + i] = v[471] * t[4448 + i] + v[278] * t[7536 + i];
  v[479] = v[466] * v[41];
  for (int i = 0; i < 12; ++i) t[7664 + i] = v[41] * t[7456 + i] + v[466] * t[656 + i];
  v[480] = v[478] - v[475];
  for (int i = 0; i < 12; ++i) t[7680 + i] = t[7648 + i] - t[7600 + i];
  v[481] = v[433] - v[477];
  for (int i = 0; i < 12; ++i) t[7696 + i] = t[6928 + i] - t[7632 + i];
  v[482] = v[474] - v[432];
  for (int i = 0; i < 12; ++i) t[7712 + i] = t[7584 + i] - t[6912 + i];
  {
  static constexpr TapeNode n{TapeOp::kNeg, 434, -1, (0x0p+0)};
  v[483] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 483);
  for (int i = 0; i < 12; ++i) t[7728 + i] = d.a * t[6944 + i];
  }
  {
  static constexpr TapeNode n{TapeOp::kNeg, 298, -1, (0x0p+0)};
  v[484] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 484);
  for (int i = 0; i < 4; ++i) t[7744 + i] = d.a * t[4768 + i];
  }
  {
  static constexpr TapeNode n{TapeOp::kNeg, 223, -1, (0x0p+0)};
  v[485] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 485);
  for (int i = 0; i < 8; ++i) t[7760 + i] = d.a * t[3568 + i];
  }
  {
  const double sine = std::sin(v[54]), cosine = std::cos(v[54]);
  v[486] = sine;
  for (int i = 0; i < 4; ++i) t[7776 + i] = cosine * t[864 + i];
  }
  {
  const double sine = std::sin(v[53]), cosine = std::cos(v[53]);
  v[487] = sine;
  for (int i = 0; i < 4; ++i) t[7792 + i] = cosine * t[848 + i];
  for (int i = 0; i < 4; ++i) packed[732 + i] = t[7792 + i];
  }
  {
  const double sine = std::sin(v[52]), cosine = std::cos(v[52]);
  v[488] = sine;
  for (int i = 0; i < 4; ++i) t[7808 + i] = cosine * t[832 + i];
  }
  {
  const double sine = std::sin(v[54]), cosine = std::cos(v[54]);
  v[489] = cosine;
  for (int i = 0; i < 4; ++i) t[7824 + i] = (-sine) * t[864 + i];
  }
  {
  const double sine = std::sin(v[53]), cosine = std::cos(v[53]);
  v[490] = cosine;
  for (int i = 0; i < 4; ++i) t[7840 + i] = (-sine) * t[848 + i];
  for (int i = 0; i < 4; ++i) packed[736 + i] = t[7840 + i];
  }
  {
  const double sine = std::sin(v[52]), cosine = std::cos(v[52]);
  v[491] = cosine;
  for (int i = 0; i < 4; ++i) t[7856 + i] = (-sine) * t[832 + i];
  for (int i = 0; i < 4; ++i) packed[740 + i] = t[7856 + i];
  }
  v[492] = v[483] + v[172];
  for (int i = 0; i < 12; ++i) t[7872 + i] = t[7728 + i] + t[2752 + i];
  for (int i = 0; i < 12; ++i) packed[744 + i] = t[7872 + i];
  v[493] = v[443] + v[483];
  for (int i = 0; i < 12; ++i) t[7888 + i] = t[7088 + i] + t[7728 + i];
  v[494] = v[493] + v[174];
  for (int i = 0; i < 12; ++i) t[7904 + i] = t[7888 + i] + t[2784 + i];
  v[495] = v[494] * (0x1.2e66666666666p+4);
  for (int i = 0; i < 12; ++i) t[7920 + i] = (0x1.2e66666666666p+4) * t[7904 + i];
  v[496] = v[495] * (-0x1.3333333333333p-2);
  for (int i = 0; i < 12; ++i) t[7936 + i] = (-0x1.3333333333333p-2) * t[7920 + i];
  v[497] = v[489] * (-0x1.9cb8d0369d039p+16);
  for (int i = 0; i < 4; ++i) t[7952 + i] = (-0x1.9cb8d0369d039p+16) * t[7824 + i];
  v[498] = v[484] * (-0x1.38e12f95585d1p-17);
  for (int i = 0; i < 4; ++i) t[7968 + i] = (-0x1.38e12f95585d1p-17) * t[7744 + i];
  {
  static constexpr TapeNode n{TapeOp::kNeg, 488, -1, (0x0p+0)};
  v[499] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 499);
  for (int i = 0; i < 4; ++i) t[7984 + i] = d.a * t[7808 + i];
  for (int i = 0; i < 4; ++i) packed[756 + i] = t[7984 + i];
  }
  {
  static constexpr TapeNode n{TapeOp::kNeg, 486, -1, (0x0p+0)};
  v[500] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 500);
  for (int i = 0; i < 4; ++i) t[8000 + i] = d.a * t[7776 + i];
  }
  v[501] = v[19] * v[492];
  for (int i = 0; i < 12; ++i) t[8016 + i] = v[492] * t[304 + i] + v[19] * t[7872 + i];
  v[502] = v[24] * v[492];
  for (int i = 0; i < 12; ++i) t[8032 + i] = v[492] * t[384 + i] + v[24] * t[7872 + i];
  v[503] = v[502] + v[459];
  for (int i = 0; i < 12; ++i) t[8048 + i] = t[8032 + i] + t[7344 + i];
  for (int i = 0; i < 12; ++i) packed[760 + i] = t[8048 + i];
  v[504] = v[468] + v[503];
  for (int i = 0; i < 12; ++i) t[8064 + i] = t[7488 + i] + t[8048 + i];
  v[505] = v[279] + v[496];
  for (int i = 0; i < 12; ++i) t[8080 + i] = t[4464 + i] + t[7936 + i];
  v[506] = v[38] * v[503];
  for (int i = 0; i < 12; ++i) t[8096 + i] = v[503] * t[608 + i] + v[38] * t[8048 + i];
  v[507] = v[25] * v[503];
  for (int i = 0; i < 12; ++i) t[8112 + i] = v[503] * t[400 + i] + v[25] * t[8048 + i];
  v[508] = v[504] * (0x1.9p+7);
  for (int i = 0; i < 12; ++i) t[8128 + i] = (0x1.9p+7) * t[8064 + i];
  v[509] = v[500] * (-0x1.9cb8d0369d039p+16);
  for (int i = 0; i < 4; ++i) t[8144 + i] = (-0x1.9cb8d0369d039p+16) * t[8000 + i];
  v[510] = v[509] + v[44];
  for (int i = 0; i < 4; ++i) t[8160 + i] = t[8144 + i] + t[704 + i];
  for (int i = 0; i < 4; ++i) packed[772 + i] = t[8160 + i];
  v[511] = v[490] * v[510];
  for (int i = 0; i < 4; ++i) t[8176 + i] = v[510] * t[7840 + i] + v[490] * t[8160 + i];
  v[512] = v[487] * v[510];
  for (int i = 0; i < 4; ++i) t[8192 + i] = v[510] * t[7792 + i] + v[487] * t[8160 + i];
  v[513] = v[485] - v[199];
  for (int i = 0; i < 12; ++i) t[8208 + i] = t[7760 + i] - t[3184 + i];
  for (int i = 0; i < 12; ++i) packed[776 + i] = t[8208 + i];
  v[514] = v[513] * (-0x1.c7ae147ae147bp+2);
  for (int i = 0; i < 12; ++i) t[8224 + i] = (-0x1.c7ae147ae147bp+2) * t[8208 + i];
  v[515] = v[513] * (0x1.a7740da740da7p+9);
  for (int i = 0; i < 12; ++i) t[8240 + i] = (0x1.a7740da740da7p+9) * t[8208 + i];
  v[516] = v[513] * (-0x1.c7ae147ae147bp+1);
  for (int i = 0; i < 12; ++i) t[8256 + i] = (-0x1.c7ae147ae147bp+1) * t[8208 + i];
  v[517] = v[470] + v[516];
  for (int i = 0; i < 12; ++i) t[8272 + i] = t[7520 + i] + t[8256 + i];
  v[518] = v[261] + v[515];
  for (int i = 0; i < 12; ++i) t[8288 + i] = t[4176 + i] + t[8240 + i];
  v[519] = v[448] + v[514];
  for (int i = 0; i < 12; ++i) t[8304 + i] = t[7168 + i] + t[8224 + i];
  v[520] = v[480] + v[519];
  for (int i = 0; i < 12; ++i) t[8320 + i] = t[7680 + i] + t[8304 + i];
  v[521] = v[38] * v[513];
  for (int i = 0; i < 12; ++i) t[8336 + i] = v[513] * t[608 + i] + v[38] * t[8208 + i];
  v[522] = v[25] * v[513];
  for (int i = 0; i < 12; ++i) t[8352 + i] = v[513] * t[400 + i] + v[25] * t[8208 + i];
  v[523] = v[284] + v[521];
  for (int i = 0; i < 12; ++i) t[8368 + i] = t[4544 + i] + t[8336 + i];
  v[524] = v[523] + v[381];
  for (int i = 0; i < 12; ++i) t[8384 + i] = t[8368 + i] + t[6096 + i];
  v[525] = v[524] * (0x1.f48p+11);
  for (int i = 0; i < 12; ++i) t[8400 + i] = (0x1.f48p+11) * t[8384 + i];
  v[526] = v[517] * (0x1.9p+7);
  for (int i = 0; i < 12; ++i) t[8416 + i] = (0x1.9p+7) * t[8272 + i];
  v[527] = v[526] * (-0x1.c7ae147ae147bp+1);
  for (int i = 0; i < 12; ++i) t[8432 + i] = (-0x1.c7ae147ae147bp+1) * t[8416 + i];
  v[528] = v[518] + v[527];
  for (int i = 0; i < 12; ++i) t[8448 + i] = t[8288 + i] + t[8432 + i];
  v[529] = v[382] + v[525];
  for (int i = 0; i < 12; ++i) t[8464 + i] = t[6112 + i] + t[8400 + i];
  for (int i = 0; i < 12; ++i) packed[788 + i] = t[8464 + i];
  v[530] = v[38] * v[529];
  for (int i = 0; i < 12; ++i) t[8480 + i] = v[529] * t[608 + i] + v[38] * t[8464 + i];
  v[531] = v[25] * v[529];
  for (int i = 0; i < 12; ++i) t[8496 + i] = v[529] * t[400 + i] + v[25] * t[8464 + i];
  v[532] = v[522] - v[283];
  for (int i = 0; i < 12; ++i) t[8512 + i] = t[8352 + i] - t[4528 + i];
  v[533] = v[532] - v[282];
  for (int i = 0; i < 12; ++i) t[8528 + i] = t[8512 + i] - t[4512 + i];
  v[534] = v[533] * (0x1.4a5d2de3ef5p+13);
  for (int i = 0; i < 12; ++i) t[8544 + i] = (0x1.4a5d2de3ef5p+13) * t[8528 + i];
  v[535] = v[533] * (-0x1.16a9264e209ddp+3);
  for (int i = 0; i < 12; ++i) t[8560 + i] = (-0x1.16a9264e209ddp+3) * t[8528 + i];
  v[536] = v[520] + v[535];
  for (int i = 0; i < 12; ++i) t[8576 + i] = t[8320 + i] + t[8560 + i];
  v[537] = v[384] + v[534];
  for (int i = 0; i < 12; ++i) t[8592 + i] = t[6144 + i] + t[8544 + i];
  {
  static constexpr TapeNode n{TapeOp::kNeg, 501, -1, (0x0p+0)};
  v[538] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 538);
  for (int i = 0; i < 12; ++i) t[8608 + i] = d.a * t[8016 + i];
  }
  v[539] = v[538] - v[454];
  for (int i = 0; i < 12; ++i) t[8624 + i] = t[8608 + i] - t[7264 + i];
  v[540] = v[539] + v[169];
  for (int i = 0; i < 12; ++i) t[8640 + i] = t[8624 + i] + t[2704 + i];
  for (int i = 0; i < 12; ++i) packed[800 + i] = t[8640 + i];
  v[541] = v[469] + v[539];
  for (int i = 0; i < 12; ++i) t[8656 + i] = t[7504 + i] + t[8624 + i];
  v[542] = v[541] + v[171];
  for (int i = 0; i < 12; ++i) t[8672 + i] = t[8656 + i] + t[2736 + i];
  v[543] = v[38] * v[540];
  for (int i = 0; i < 12; ++i) t[8688 + i] = v[540] * t[608 + i] + v[38] * t[8640 + i];
  v[544] = v[25] * v[540];
  for (int i = 0; i < 12; ++i) t[8704 + i] = v[540] * t[400 + i] + v[25] * t[8640 + i];
  v[545] = v[542] * (0x1.9p+7);
  for (int i = 0; i < 12; ++i) t[8720 + i] = (0x1.9p+7) * t[8672 + i];
  v[546] = v[545] * (0x1.c7ae147ae147bp+1);
  for (int i = 0; i < 12; ++i) t[8736 + i] = (0x1.c7ae147ae147bp+1) * t[8720 + i];
  v[547] = v[536] * (0x1.518p+11);
  for (int i = 0; i < 12; ++i) t[8752 + i] = (0x1.518p+11) * t[8576 + i];
  v[548] = v[547] * (-0x1.c7ae147ae147bp+2);
  for (int i = 0; i < 12; ++i) t[8768 + i] = (-0x1.c7ae147ae147bp+2) * t[8752 + i];
  v[549] = v[547] * (-0x1.16a9264e209ddp+3);
  for (int i = 0; i < 12; ++i) t[8784 + i] = (-0x1.16a9264e209ddp+3) * t[8752 + i];
  v[550] = v[537] + v[549];
  for (int i = 0; i < 12; ++i) t[8800 + i] = t[8592 + i] + t[8784 + i];
  for (int i = 0; i < 12; ++i) packed[812 + i] = t[8800 + i];
  v[551] = v[526] + v[547];
  for (int i = 0; i < 12; ++i) t[8816 + i] = t[8416 + i] + t[8752 + i];
  v[552] = v[460] + v[551];
  for (int i = 0; i < 12; ++i) t[8832 + i] = t[7360 + i] + t[8816 + i];
  for (int i = 0; i < 12; ++i) packed[824 + i] = t[8832 + i];
  v[553] = v[365] + v[546];
  for (int i = 0; i < 12; ++i) t[8848 + i] = t[5840 + i] + t[8736 + i];
  v[554] = v[507] + v[543];
  for (int i = 0; i < 12; ++i) t[8864 + i] = t[8112 + i] + t[8688 + i];
  v[555] = v[554] + v[479];
  for (int i = 0; i < 12; ++i) t[8880 + i] = t[8864 + i] + t[7664 + i];
  v[556] = v[481] + v[555];
  for (int i = 0; i < 12; ++i) t[8896 + i] = t[7696 + i] + t[8880 + i];
  v[557] = v[39] * v[552];
  for (int i = 0; i < 12; ++i) t[8912 + i] = v[552] * t[624 + i] + v[39] * t[8832 + i];
  v[558] = v[23] * v[552];
  for (int i = 0; i < 12; ++i) t[8928 + i] = v[552] * t[368 + i] + v[23] * t[8832 + i];
  v[559] = v[38] * v[550];
  for (int i = 0; i < 12; ++i) t[8944 + i] = v[550] * t[608 + i] + v[38] * t[8800 + i];
  v[560] = v[25] * v[550];
  for (int i = 0; i < 12; ++i) t[8960 + i] = v[550] * t[400 + i] + v[25] * t[8800 + i];
  v[561] = v[531] - v[559];
  for (int i = 0; i < 12; ++i) t[8976 + i] = t[8496 + i] - t[8944 + i];
  v[562] = v[544] - v[506];
  for (int i = 0; i < 12; ++i) t[8992 + i] = t[8704 + i] - t[8096 + i];
  v[563] = v[562] - v[476];
  for (int i = 0; i < 12; ++i) t[9008 + i] = t[8992 + i] - t[7616 + i];
  v[564] = v[482] + v[563];
  for (int i = 0; i < 12; ++i) t[9024 + i] = t[7712 + i] + t[9008 + i];
  v[565] = v[564] + v[168];
  for (int i = 0; i < 12; ++i) t[9040 + i] = t[9024 + i] + t[2688 + i];
  v[566] = v[357] + v[561];
  for (int i = 0; i < 12; ++i) t[9056 + i] = t[5712 + i] + t[8976 + i];
  for (int i = 0; i < 12; ++i) packed[836 + i] = t[9056 + i];
  v[567] = v[560] + v[530];
  for (int i = 0; i < 12; ++i) t[9072 + i] = t[8960 + i] + t[8480 + i];
  v[568] = v[528] + v[567];
  for (int i = 0; i < 12; ++i) t[9088 + i] = t[8448 + i] + t[9072 + i];
  v[569] = v[568] + v[548];
  for (int i = 0; i < 12; ++i) t[9104 + i] = t[9088 + i] + t[8768 + i];
  for (int i = 0; i < 12; ++i) packed[848 + i] = t[9104 + i];
  v[570] = v[19] * v[569];
  for (int i = 0; i < 12; ++i) t[9120 + i] = v[569] * t[304 + i] + v[19] * t[9104 + i];
  v[571] = v[24] * v[569];
  for (int i = 0; i < 12; ++i) t[9136 + i] = v[569] * t[384 + i] + v[24] * t[9104 + i];
  v[572] = v[19] * v[566];
  for (int i = 0; i < 12; ++i) t[9152 + i] = v[566] * t[304 + i] + v[19] * t[9056 + i];
  v[573] = v[24] * v[566];
  for (int i = 0; i < 12; ++i) t[9168 + i] = v[566] * t[384 + i] + v[24] * t[9056 + i];
  v[574] = v[565] * (0x1.518p+11);
  for (int i = 0; i < 12; ++i) t[9184 + i] = (0x1.518p+11) * t[9040 + i];
  for (int i = 0; i < 12; ++i) packed[860 + i] = t[9184 + i];
  v[575] = v[574] * (0x1.16a9264e209ddp+3);
  for (int i = 0; i < 12; ++i) t[9200 + i] = (0x1.16a9264e209ddp+3) * t[9184 + i];
  v[576] = v[556] * (0x1.518p+11);
  for (int i = 0; i < 12; ++i) t[9216 + i] = (0x1.518p+11) * t[8896 + i];
  for (int i = 0; i < 12; ++i) packed[872 + i] = t[9216 + i];
  v[577] = v[551] * (0x1.3333333333333p-1);
  for (int i = 0; i < 12; ++i) t[9232 + i] = (0x1.3333333333333p-1) * t[8816 + i];
  v[578] = v[38] * v[576];
  for (int i = 0; i < 12; ++i) t[9248 + i] = v[576] * t[608 + i] + v[38] * t[9216 + i];
  v[579] = v[25] * v[576];
  for (int i = 0; i < 12; ++i) t[9264 + i] = v[576] * t[400 + i] + v[25] * t[9216 + i];
  v[580] = v[38] * v[574];
  for (int i = 0; i < 12; ++i) t[9280 + i] = v[574] * t[608 + i] + v[38] * t[9184 + i];
  v[581] = v[25] * v[574];
  for (int i = 0; i < 12; ++i) t[9296 + i] = v[574] * t[400 + i] + v[25] * t[9184 + i];
  v[582] = v[581] + v[578];
  for (int i = 0; i < 12; ++i) t[9312 + i] = t[9296 + i] + t[9248 + i];
  v[583] = v[545] + v[582];
  for (int i = 0; i < 12; ++i) t[9328 + i] = t[8720 + i] + t[9312 + i];
  for (int i = 0; i < 12; ++i) packed[884 + i] = t[9328 + i];
  v[584] = v[407] + v[575];
  for (int i = 0; i < 12; ++i) t[9344 + i] = t[6512 + i] + t[9200 + i];
  v[585] = v[553] + v[584];
  for (int i = 0; i < 12; ++i) t[9360 + i] = t[8848 + i] + t[9344 + i];
  v[586] = v[571] + v[572];
  for (int i = 0; i < 12; ++i) t[9376 + i] = t[9136 + i] + t[9152 + i];
  v[587] = v[263] + v[586];
  for (int i = 0; i < 12; ++i) t[9392 + i] = t[4208 + i] + t[9376 + i];
  v[588] = v[132] + v[587];
  for (int i = 0; i < 12; ++i) t[9408 + i] = t[2112 + i] + t[9392 + i];
  v[589] = v[579] - v[580];
  for (int i = 0; i < 12; ++i) t[9424 + i] = t[9264 + i] - t[9280 + i];
  v[590] = v[573] - v[570];
  for (int i = 0; i < 12; ++i) t[9440 + i] = t[9168 + i] - t[9120 + i];
  v[591] = v[472] + v[590];
  for (int i = 0; i < 12; ++i) t[9456 + i] = t[7552 + i] + t[9440 + i];
  v[592] = v[591] + v[577];
  for (int i = 0; i < 12; ++i) t[9472 + i] = t[9456 + i] + t[9232 + i];
  for (int i = 0; i < 12; ++i) packed[896 + i] = t[9472 + i];
  v[593] = v[508] + v[589];
  for (int i = 0; i < 12; ++i) t[9488 + i] = t[8128 + i] + t[9424 + i];
  for (int i = 0; i < 12; ++i) packed[908 + i] = t[9488 + i];
  v[594] = v[19] * v[593];
  for (int i = 0; i < 12; ++i) t[9504 + i] = v[593] * t[304 + i] + v[19] * t[9488 + i];
  v[595] = v[24] * v[593];
  for (int i = 0; i < 12; ++i) t[9520 + i] = v[593] * t[384 + i] + v[24] * t[9488 + i];
  v[596] = v[39] * v[592];
  for (int i = 0; i < 12; ++i) t[9536 + i] = v[592] * t[624 + i] + v[39] * t[9472 + i];
  v[597] = v[23] * v[592];
  for (int i = 0; i < 12; ++i) t[9552 + i] = v[592] * t[368 + i] + v[23] * t[9472 + i];
  v[598] = v[19] * v[583];
  for (int i = 0; i < 12; ++i) t[9568 + i] = v[583] * t[304 + i] + v[19] * t[9328 + i];
  v[599] = v[24] * v[583];
  for (int i = 0; i < 12; ++i) t[9584 + i] = v[583] * t[384 + i] + v[24] * t[9328 + i];
  {
  static constexpr TapeNode n{TapeOp::kNeg, 587, -1, (0x0p+0)};
  v[600] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 600);
  for (int i = 0; i < 12; ++i) t[9600 + i] = d.a * t[9392 + i];
  }
  {
  static constexpr TapeNode n{TapeOp::kNeg, 584, -1, (0x0p+0)};
  v[601] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 601);
  for (int i = 0; i < 12; ++i) t[9616 + i] = d.a * t[9344 + i];
  }
  v[602] = v[599] + v[594];
  for (int i = 0; i < 12; ++i) t[9632 + i] = t[9584 + i] + t[9504 + i];
  v[603] = v[462] + v[602];
  for (int i = 0; i < 12; ++i) t[9648 + i] = t[7392 + i] + t[9632 + i];
  v[604] = v[464] + v[603];
  for (int i = 0; i < 12; ++i) t[9664 + i] = t[7424 + i] + t[9648 + i];
  for (int i = 0; i < 12; ++i) packed[920 + i] = t[9664 + i];
  v[605] = v[180] * v[604];
  for (int i = 0; i < 12; ++i) t[9680 + i] = v[604] * t[2880 + i] + v[180] * t[9664 + i];
  v[606] = v[179] * v[604];
  for (int i = 0; i < 12; ++i) t[9696 + i] = v[604] * t[2864 + i] + v[179] * t[9664 + i];
  v[607] = v[288] * v[604];
  for (int i = 0; i < 12; ++i) t[9712 + i] = v[604] * t[4608 + i] + v[288] * t[9664 + i];
  v[608] = v[289] * v[604];
  for (int i = 0; i < 12; ++i) t[9728 + i] = v[604] * t[4624 + i] + v[289] * t[9664 + i];
  v[609] = v[603] * (-0x1.6b851eb851eb8p-1);
  for (int i = 0; i < 12; ++i) t[9744 + i] = (-0x1.6b851eb851eb8p-1) * t[9648 + i];
  v[610] = v[603] * (0x1.0eb851eb851ecp+2);
  for (int i = 0; i < 12; ++i) t[9760 + i] = (0x1.0eb851eb851ecp+2) * t[9648 + i];
  v[611] = v[582] * (0x1.c7ae147ae147bp+2);
  for (int i = 0; i < 12; ++i) t[9776 + i] = (0x1.c7ae147ae147bp+2) * t[9312 + i];
  v[612] = v[585] + v[611];
  for (int i = 0; i < 12; ++i) t[9792 + i] = t[9360 + i] + t[9776 + i];
  v[613] = v[505] + v[612];
  for (int i = 0; i < 12; ++i) t[9808 + i] = t[8080 + i] + t[9792 + i];
  v[614] = v[595] - v[598];
  for (int i = 0; i < 12; ++i) t[9824 + i] = t[9520 + i] - t[9568 + i];
  v[615] = v[495] + v[614];
  for (int i = 0; i < 12; ++i) t[9840 + i] = t[7920 + i] + t[9824 + i];
  for (int i = 0; i < 12; ++i) packed[932 + i] = t[9840 + i];
  v[616] = v[39] * v[615];
  for (int i = 0; i < 12; ++i) t[9856 + i] = v[615] * t[624 + i] + v[39] * t[9840 + i];
  v[617] = v[23] * v[615];
  for (int i = 0; i < 12; ++i) t[9872 + i] = v[615] * t[368 + i] + v[23] * t[9840 + i];
  v[618] = v[617] + v[557];
  for (int i = 0; i < 12; ++i) t[9888 + i] = t[9872 + i] + t[8912 + i];
  v[619] = v[463] + v[618];
  for (int i = 0; i < 12; ++i) t[9904 + i] = t[7408 + i] + t[9888 + i];
  for (int i = 0; i < 12; ++i) packed[944 + i] = t[9904 + i];
  v[620] = v[153] * v[619];
  for (int i = 0; i < 12; ++i) t[9920 + i] = v[619] * t[2448 + i] + v[153] * t[9904 + i];
  v[621] = v[158] * v[619];
  for (int i = 0; i < 12; ++i) t[9936 + i] = v[619] * t[2528 + i] + v[158] * t[9904 + i];
  v[622] = v[97] * v[619];
  for (int i = 0; i < 12; ++i) t[9952 + i] = v[619] * t[1552 + i] + v[97] * t[9904 + i];
  v[623] = v[288] * v[619];
  for (int i = 0; i < 12; ++i) t[9968 + i] = v[619] * t[4608 + i] + v[288] * t[9904 + i];
  v[624] = v[292] * v[619];
  for (int i = 0; i < 12; ++i) t[9984 + i] = v[619] * t[4672 + i] + v[292] * t[9904 + i];
  v[625] = v[618] * (0x1.6b851eb851eb8p-1);
  for (int i = 0; i < 12; ++i) t[10000 + i] = (0x1.6b851eb851eb8p-1) * t[9888 + i];
  v[626] = v[618] * (-0x1.3333333333333p-2);
  for (int i = 0; i < 12; ++i) t[10016 + i] = (-0x1.3333333333333p-2) * t[9888 + i];
  v[627] = v[614] * (-0x1.3333333333333p-1);
  for (int i = 0; i < 12; ++i) t[10032 + i] = (-0x1.3333333333333p-1) * t[9824 + i];
  v[628] = v[613] + v[627];
  for (int i = 0; i < 12; ++i) t[10048 + i] = t[9808 + i] + t[10032 + i];
  for (int i = 0; i < 12; ++i) packed[956 + i] = t[10048 + i];
  v[629] = v[588] + v[625];
  for (int i = 0; i < 12; ++i) t[10064 + i] = t[9408 + i] + t[10000 + i];
  v[630] = v[608] - v[624];
  for (int i = 0; i < 12; ++i) t[10080 + i] = t[9728 + i] - t[9984 + i];
  v[631] = v[558] - v[616];
  for (int i = 0; i < 12; ++i) t[10096 + i] = t[8928 + i] - t[9856 + i];
  v[632] = v[631] * (-0x1.0eb851eb851ecp+2);
  for (int i = 0; i < 12; ++i) t[10112 + i] = (-0x1.0eb851eb851ecp+2) * t[10096 + i];
  v[633] = v[631] * (0x1.3333333333333p-2);
  for (int i = 0; i < 12; ++i) t[10128 + i] = (0x1.3333333333333p-2) * t[10096 + i];
  v[634] = v[630] * (0x1.38e12f95585d1p-17);
  for (int i = 0; i < 12; ++i) t[10144 + i] = (0x1.38e12f95585d1p-17) * t[10080 + i];
  v[635] = v[629] + v[632];
  for (int i = 0; i < 12; ++i) t[10160 + i] = t[10064 + i] + t[10112 + i];
  v[636] = v[465] + v[631];
  for (int i = 0; i < 12; ++i) t[10176 + i] = t[7440 + i] + t[10096 + i];
  for (int i = 0; i < 12; ++i) packed[968 + i] = t[10176 + i];
  v[637] = v[214] * v[636];
  for (int i = 0; i < 12; ++i) t[10192 + i] = v[636] * t[3424 + i] + v[214] * t[10176 + i];
  v[638] = v[213] * v[636];
  for (int i = 0; i < 12; ++i) t[10208 + i] = v[636] * t[3408 + i] + v[213] * t[10176 + i];
  v[639] = v[100] * v[636];
  for (int i = 0; i < 12; ++i) t[10224 + i] = v[636] * t[1600 + i] + v[100] * t[10176 + i];
  v[640] = v[289] * v[636];
  for (int i = 0; i < 12; ++i) t[10240 + i] = v[636] * t[4624 + i] + v[289] * t[10176 + i];
  v[641] = v[292] * v[636];
  for (int i = 0; i < 12; ++i) t[10256 + i] = v[636] * t[4672 + i] + v[292] * t[10176 + i];
  v[642] = v[39] * v[628];
  for (int i = 0; i < 12; ++i) t[10272 + i] = v[628] * t[624 + i] + v[39] * t[10048 + i];
  v[643] = v[23] * v[628];
  for (int i = 0; i < 12; ++i) t[10288 + i] = v[628] * t[368 + i] + v[23] * t[10048 + i];
  v[644] = v[597] + v[642];
  for (int i = 0; i < 12; ++i) t[10304 + i] = t[9552 + i] + t[10272 + i];
  v[645] = v[88] + v[644];
  for (int i = 0; i < 12; ++i) t[10320 + i] = t[1408 + i] + t[10304 + i];
  v[646] = v[645] + v[633];
  for (int i = 0; i < 12; ++i) t[10336 + i] = t[10320 + i] + t[10128 + i];
  v[647] = v[646] + v[609];
  for (int i = 0; i < 12; ++i) t[10352 + i] = t[10336 + i] + t[9744 + i];
  v[648] = v[639] + v[622];
  for (int i = 0; i < 12; ++i) t[10368 + i] = t[10224 + i] + t[9952 + i];
  v[649] = v[638] + v[621];
  for (int i = 0; i < 12; ++i) t[10384 + i] = t[10208 + i] + t[9936 + i];
  v[650] = v[649] + v[606];
  for (int i = 0; i < 12; ++i) t[10400 + i] = t[10384 + i] + t[9696 + i];
  v[651] = v[637] + v[620];
  for (int i = 0; i < 12; ++i) t[10416 + i] = t[10192 + i] + t[9920 + i];
  v[652] = v[651] + v[605];
  for (int i = 0; i < 12; ++i) t[10432 + i] = t[10416 + i] + t[9680 + i];
  v[653] = v[643] - v[596];
  for (int i = 0; i < 12; ++i) t[10448 + i] = t[10288 + i] - t[9536 + i];
  v[654] = v[641] - v[607];
  for (int i = 0; i < 12; ++i) t[10464 + i] = t[10256 + i] - t[9712 + i];
  v[655] = v[623] - v[640];
  for (int i = 0; i < 12; ++i) t[10480 + i] = t[9968 + i] - t[10240 + i];
  v[656] = v[655] * (0x1.38e12f95585d1p-17);
  for (int i = 0; i < 12; ++i) t[10496 + i] = (0x1.38e12f95585d1p-17) * t[10480 + i];
  v[657] = v[654] * (0x1.38e12f95585d1p-17);
  for (int i = 0; i < 12; ++i) t[10512 + i] = (0x1.38e12f95585d1p-17) * t[10464 + i];
  v[658] = v[652] * (0x1.38e12f95585d1p-17);
  for (int i = 0; i < 12; ++i) t[10528 + i] = (0x1.38e12f95585d1p-17) * t[10432 + i];
  v[659] = v[650] * (0x1.38e12f95585d1p-17);
  for (int i = 0; i < 12; ++i) t[10544 + i] = (0x1.38e12f95585d1p-17) * t[10400 + i];
  v[660] = v[648] * (0x1.38e12f95585d1p-17);
  for (int i = 0; i < 12; ++i) t[10560 + i] = (0x1.38e12f95585d1p-17) * t[10368 + i];
  v[661] = v[660] - v[600];
  for (int i = 0; i < 12; ++i) t[10576 + i] = t[10560 + i] - t[9600 + i];
  v[662] = v[659] - v[612];
  for (int i = 0; i < 12; ++i) t[10592 + i] = t[10544 + i] - t[9792 + i];
  v[663] = v[658] - v[601];
  for (int i = 0; i < 12; ++i) t[10608 + i] = t[10528 + i] - t[9616 + i];
  v[664] = v[657] - v[647];
  for (int i = 0; i < 12; ++i) t[10624 + i] = t[10512 + i] - t[10352 + i];
  v[665] = v[656] - v[635];
  for (int i = 0; i < 12; ++i) t[10640 + i] = t[10496 + i] - t[10160 + i];
  v[666] = v[663] + v[1];
  for (int i = 0; i < 16; ++i) t[10656 + i] = t[10608 + i] + t[16 + i];
  v[667] = v[662] + v[2];
  for (int i = 0; i < 16; ++i) t[10672 + i] = t[10592 + i] + t[32 + i];
  v[668] = v[661] + v[3];
  for (int i = 0; i < 12; ++i) t[10688 + i] = t[10576 + i] + t[48 + i];
  v[669] = v[131] + v[653];
  for (int i = 0; i < 12; ++i) t[10704 + i] = t[2096 + i] + t[10448 + i];
  v[670] = v[669] + v[610];
  for (int i = 0; i < 12; ++i) t[10720 + i] = t[10704 + i] + t[9760 + i];
  v[671] = v[670] + v[626];
  for (int i = 0; i < 12; ++i) t[10736 + i] = t[10720 + i] + t[10016 + i];
  v[672] = v[634] - v[671];
  for (int i = 0; i < 12; ++i) t[10752 + i] = t[10144 + i] - t[10736 + i];
  for (int i = 0; i < 12; ++i) packed[980 + i] = t[10752 + i];
  v[673] = v[497] + (0x1.ac5cd0369d039p+16);
  for (int i = 0; i < 4; ++i) t[10768 + i] = t[7952 + i];
  v[674] = v[673] + (0x1p+2);
  for (int i = 0; i < 4; ++i) t[10784 + i] = t[10768 + i];
  v[675] = v[674] + v[51];
  for (int i = 0; i < 4; ++i) t[10800 + i] = t[10784 + i] + t[816 + i];
  v[676] = v[675] + v[49];
  for (int i = 0; i < 4; ++i) t[10816 + i] = t[10800 + i] + t[784 + i];
  v[677] = v[676] + v[48];
  for (int i = 0; i < 4; ++i) t[10832 + i] = t[10816 + i] + t[768 + i];
  {
  static constexpr TapeNode n{TapeOp::kConstMinus, 497, -1, (0x1.ac5cd0369d039p+16)};
  v[678] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 678);
  for (int i = 0; i < 4; ++i) t[10848 + i] = d.a * t[7952 + i];
  }
  v[679] = v[678] + (0x1.a6b40da740da8p+11);
  for (int i = 0; i < 4; ++i) t[10864 + i] = t[10848 + i];
  v[680] = v[679] + (0x1.0b5570a3d70a4p+17);
  for (int i = 0; i < 4; ++i) t[10880 + i] = t[10864 + i];
  v[681] = v[680] + v[51];
  for (int i = 0; i < 4; ++i) t[10896 + i] = t[10880 + i] + t[816 + i];
  v[682] = v[677] + v[681];
  for (int i = 0; i < 4; ++i) t[10912 + i] = t[10832 + i] + t[10896 + i];
  v[683] = v[677] - v[681];
  for (int i = 0; i < 4; ++i) t[10928 + i] = t[10832 + i] - t[10896 + i];
  v[684] = v[683] * (0x1p-1);
  for (int i = 0; i < 4; ++i) t[10944 + i] = (0x1p-1) * t[10928 + i];
  for (int i = 0; i < 4; ++i) packed[992 + i] = t[10944 + i];
  v[685] = v[682] * (0x1p-1);
  for (int i = 0; i < 4; ++i) t[10960 + i] = (0x1p-1) * t[10912 + i];
  v[686] = v[487] * v[684];
  for (int i = 0; i < 4; ++i) t[10976 + i] = v[684] * t[7792 + i] + v[487] * t[10944 + i];
  v[687] = v[490] * v[684];
  for (int i = 0; i < 4; ++i) t[10992 + i] = v[684] * t[7840 + i] + v[490] * t[10944 + i];
  v[688] = v[686] + v[511];
  for (int i = 0; i < 4; ++i) t[11008 + i] = t[10976 + i] + t[8176 + i];
  v[689] = v[688] + v[119];
  for (int i = 0; i < 4; ++i) t[11024 + i] = t[11008 + i] + t[1904 + i];
  for (int i = 0; i < 4; ++i) packed[996 + i] = t[11024 + i];
  v[690] = v[23] * v[689];
  for (int i = 0; i < 4; ++i) t[11040 + i] = v[689] * t[368 + i] + v[23] * t[11024 + i];
  v[691] = v[39] * v[689];
  for (int i = 0; i < 4; ++i) t[11056 + i] = v[689] * t[624 + i] + v[39] * t[11024 + i];
  {
  static constexpr TapeNode n{TapeOp::kNeg, 691, -1, (0x0p+0)};
  v[692] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 692);
  for (int i = 0; i < 4; ++i) t[11072 + i] = d.a * t[11056 + i];
  }
  {
  static constexpr TapeNode n{TapeOp::kNeg, 689, -1, (0x0p+0)};
  v[693] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 693);
  for (int i = 0; i < 4; ++i) t[11088 + i] = d.a * t[11024 + i];
  for (int i = 0; i < 4; ++i) packed[1000 + i] = t[11088 + i];
  }
  v[694] = v[39] * v[693];
  for (int i = 0; i < 4; ++i) t[11104 + i] = v[693] * t[624 + i] + v[39] * t[11088 + i];
  v[695] = v[23] * v[693];
  for (int i = 0; i < 4; ++i) t[11120 + i] = v[693] * t[368 + i] + v[23] * t[11088 + i];
  v[696] = v[692] + (-0x1.36dce3bcd35a8p+9);
  for (int i = 0; i < 4; ++i) t[11136 + i] = t[11072 + i];
  v[697] = v[690] + (-0x1.cf02b0f27bb31p+11);
  for (int i = 0; i < 4; ++i) t[11152 + i] = t[11040 + i];
  v[698] = v[697] + v[352];
  for (int i = 0; i < 4; ++i) t[11168 + i] = t[11152 + i] + t[5632 + i];
  v[699] = v[698] + v[107];
  for (int i = 0; i < 4; ++i) t[11184 + i] = t[11168 + i] + t[1712 + i];
  v[700] = v[348] + v[699];
  for (int i = 0; i < 4; ++i) t[11200 + i] = t[5568 + i] + t[11184 + i];
  v[701] = v[696] + v[353];
  for (int i = 0; i < 4; ++i) t[11216 + i] = t[11136 + i] + t[5648 + i];
  v[702] = v[701] + v[142];
  for (int i = 0; i < 4; ++i) t[11232 + i] = t[11216 + i] + t[2272 + i];
  v[703] = v[347] + v[702];
  for (int i = 0; i < 4; ++i) t[11248 + i] = t[5552 + i] + t[11232 + i];
  for (int i = 0; i < 4; ++i) packed[1004 + i] = t[11248 + i];
  v[704] = v[695] + v[113];
  for (int i = 0; i < 4; ++i) t[11264 + i] = t[11120 + i] + t[1808 + i];
  v[705] = v[704] + v[349];
  for (int i = 0; i < 4; ++i) t[11280 + i] = t[11264 + i] + t[5584 + i];
  v[706] = v[687] - v[512];
  for (int i = 0; i < 4; ++i) t[11296 + i] = t[10992 + i] - t[8192 + i];
  v[707] = v[685] - v[706];
  for (int i = 0; i < 4; ++i) t[11312 + i] = t[10960 + i] - t[11296 + i];
  v[708] = v[685] + v[706];
  for (int i = 0; i < 4; ++i) t[11328 + i] = t[10960 + i] + t[11296 + i];
  v[709] = v[708] + (0x1.3a7ef9db22d0ep+1);
  for (int i = 0; i < 4; ++i) t[11344 + i] = t[11328 + i];
  v[710] = v[709] + (0x1.05p+10);
  for (int i = 0; i < 4; ++i) t[11360 + i] = t[11344 + i];
  v[711] = v[707] + (0x1.83126e978d4fep-2);
  for (int i = 0; i < 4; ++i) t[11376 + i] = t[11312 + i];
  v[712] = v[711] + v[81];
  for (int i = 0; i < 4; ++i) t[11392 + i] = t[11376 + i] + t[1296 + i];
  v[713] = v[712] + v[79];
  for (int i = 0; i < 4; ++i) t[11408 + i] = t[11392 + i] + t[1264 + i];
  v[714] = v[713] + v[78];
  for (int i = 0; i < 4; ++i) t[11424 + i] = t[11408 + i] + t[1248 + i];
  v[715] = v[710] + v[81];
  for (int i = 0; i < 4; ++i) t[11440 + i] = t[11360 + i] + t[1296 + i];
  v[716] = v[184] + v[715];
  for (int i = 0; i < 4; ++i) t[11456 + i] = t[2944 + i] + t[11440 + i];
  {
  static constexpr TapeNode n{TapeOp::kNeg, 714, -1, (0x0p+0)};
  v[717] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 717);
  for (int i = 0; i < 4; ++i) t[11472 + i] = d.a * t[11424 + i];
  }
  {
  static constexpr TapeNode n{TapeOp::kNeg, 717, -1, (0x0p+0)};
  v[718] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 718);
  for (int i = 0; i < 4; ++i) t[11488 + i] = d.a * t[11472 + i];
  }
  {
  static constexpr TapeNode n{TapeOp::kNeg, 694, -1, (0x0p+0)};
  v[719] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 719);
  for (int i = 0; i < 4; ++i) t[11504 + i] = d.a * t[11104 + i];
  }
  v[720] = v[719] + v[115];
  for (int i = 0; i < 4; ++i) t[11520 + i] = t[11504 + i] + t[1840 + i];
  v[721] = v[720] + v[498];
  for (int i = 0; i < 4; ++i) t[11536 + i] = t[11520 + i] + t[7968 + i];
  for (int i = 0; i < 4; ++i) packed[1008 + i] = t[11536 + i];
  v[722] = v[718] + v[206];
  for (int i = 0; i < 4; ++i) t[11552 + i] = t[11488 + i] + t[3296 + i];
  v[723] = v[717] + v[114];
  for (int i = 0; i < 4; ++i) t[11568 + i] = t[11472 + i] + t[1824 + i];
  v[724] = v[723] + v[112];
  for (int i = 0; i < 4; ++i) t[11584 + i] = t[11568 + i] + t[1792 + i];
  v[725] = v[724] + v[345];
  for (int i = 0; i < 4; ++i) t[11600 + i] = t[11584 + i] + t[5520 + i];
  v[726] = v[184] - v[715];
  for (int i = 0; i < 4; ++i) t[11616 + i] = t[2944 + i] - t[11440 + i];
  v[727] = v[726] * (0x1p-1);
  for (int i = 0; i < 4; ++i) t[11632 + i] = (0x1p-1) * t[11616 + i];
  for (int i = 0; i < 4; ++i) packed[1012 + i] = t[11632 + i];
  v[728] = v[716] * (0x1p-1);
  for (int i = 0; i < 4; ++i) t[11648 + i] = (0x1p-1) * t[11456 + i];
  v[729] = v[499] * v[727];
  for (int i = 0; i < 4; ++i) t[11664 + i] = v[727] * t[7984 + i] + v[499] * t[11632 + i];
  v[730] = v[491] * v[727];
  for (int i = 0; i < 4; ++i) t[11680 + i] = v[727] * t[7856 + i] + v[491] * t[11632 + i];
  v[731] = v[729] + (-0x1.11f2a8b19a417p+13);
  for (int i = 0; i < 4; ++i) t[11696 + i] = t[11664 + i];
  v[732] = v[714] + (0x1.7feea77051eb7p+23);
  for (int i = 0; i < 4; ++i) t[11712 + i] = t[11424 + i];
  v[733] = v[732] + (0x1.a38601b089a05p+15);
  for (int i = 0; i < 4; ++i) t[11728 + i] = t[11712 + i];
  v[734] = v[733] + v[394];
  for (int i = 0; i < 4; ++i) t[11744 + i] = t[11728 + i] + t[6304 + i];
  v[735] = v[734] + v[351];
  for (int i = 0; i < 4; ++i) t[11760 + i] = t[11744 + i] + t[5616 + i];
  v[736] = v[735] + v[350];
  for (int i = 0; i < 4; ++i) t[11776 + i] = t[11760 + i] + t[5600 + i];
  v[737] = v[390] + v[736];
  for (int i = 0; i < 4; ++i) t[11792 + i] = t[6240 + i] + t[11776 + i];
  v[738] = v[731] + v[110];
  for (int i = 0; i < 4; ++i) t[11808 + i] = t[11696 + i] + t[1760 + i];
  v[739] = v[738] + v[143];
  for (int i = 0; i < 4; ++i) t[11824 + i] = t[11808 + i] + t[2288 + i];
  v[740] = v[346] + v[739];
  for (int i = 0; i < 4; ++i) t[11840 + i] = t[5536 + i] + t[11824 + i];
  for (int i = 0; i < 4; ++i) packed[1016 + i] = t[11840 + i];
  v[741] = v[728] + v[730];
  for (int i = 0; i < 4; ++i) t[11856 + i] = t[11648 + i] + t[11680 + i];
  v[742] = v[728] - v[730];
  for (int i = 0; i < 4; ++i) t[11872 + i] = t[11648 + i] - t[11680 + i];
  v[743] = v[742] + (0x1.c307dep+19);
  for (int i = 0; i < 4; ++i) t[11888 + i] = t[11872 + i];
  v[744] = v[743] + (0x1.b187955714ba9p+10);
  for (int i = 0; i < 4; ++i) t[11904 + i] = t[11888 + i];
  v[745] = v[741] + (0x1.7a29655051eb7p+23);
  for (int i = 0; i < 4; ++i) t[11920 + i] = t[11856 + i];
  v[746] = v[745] + (0x1.9a1492d8c2a47p+15);
  for (int i = 0; i < 4; ++i) t[11936 + i] = t[11920 + i];
  v[747] = v[746] + v[394];
  for (int i = 0; i < 4; ++i) t[11952 + i] = t[11936 + i] + t[6304 + i];
  v[748] = v[747] + v[145];
  for (int i = 0; i < 4; ++i) t[11968 + i] = t[11952 + i] + t[2320 + i];
  v[749] = v[748] + v[144];
  for (int i = 0; i < 4; ++i) t[11984 + i] = t[11968 + i] + t[2304 + i];
  v[750] = v[388] + v[749];
  for (int i = 0; i < 4; ++i) t[12000 + i] = t[6208 + i] + t[11984 + i];
  for (int i = 0; i < 4; ++i) packed[1020 + i] = t[12000 + i];
  v[751] = v[744] + v[394];
  for (int i = 0; i < 4; ++i) t[12016 + i] = t[11904 + i] + t[6304 + i];
  v[752] = v[751] + v[109];
  for (int i = 0; i < 4; ++i) t[12032 + i] = t[12016 + i] + t[1744 + i];
  v[753] = v[752] + v[108];
  for (int i = 0; i < 4; ++i) t[12048 + i] = t[12032 + i] + t[1728 + i];
  v[754] = v[389] + v[753];
  for (int i = 0; i < 4; ++i) t[12064 + i] = t[6224 + i] + t[12048 + i];
  {
  static constexpr TapeNode n{TapeOp::kConstDiv, 750, -1, (0x1p+0)};
  v[755] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 755);
  for (int i = 0; i < 4; ++i) t[12080 + i] = d.a * t[12000 + i];
  for (int i = 0; i < 4; ++i) packed[1024 + i] = t[12080 + i];
  }
  {
  static constexpr TapeNode n{TapeOp::kConstDiv, 21, -1, (0x1p+0)};
  v[756] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 756);
  for (int i = 0; i < 4; ++i) t[12096 + i] = d.a * t[336 + i];
  for (int i = 0; i < 4; ++i) packed[1028 + i] = t[12096 + i];
  }
  v[757] = v[672] * v[755];
  for (int i = 0; i < 12; ++i) t[12112 + i] = v[755] * t[10752 + i] + v[672] * t[12080 + i];
  v[758] = v[364] * v[755];
  for (int i = 0; i < 4; ++i) t[12128 + i] = v[755] * t[5824 + i] + v[364] * t[12080 + i];
  for (int i = 0; i < 4; ++i) packed[1032 + i] = t[12128 + i];
  v[759] = v[758] * v[672];
  for (int i = 0; i < 12; ++i) t[12144 + i] = v[672] * t[12128 + i] + v[758] * t[10752 + i];
  v[760] = v[758] * v[364];
  for (int i = 0; i < 4; ++i) t[12160 + i] = v[364] * t[12128 + i] + v[758] * t[5824 + i];
  v[761] = v[758] * v[363];
  for (int i = 0; i < 4; ++i) t[12176 + i] = v[363] * t[12128 + i] + v[758] * t[5808 + i];
  v[762] = v[758] * v[721];
  for (int i = 0; i < 4; ++i) t[12192 + i] = v[721] * t[12128 + i] + v[758] * t[11536 + i];
  v[763] = v[758] * v[703];
  for (int i = 0; i < 4; ++i) t[12208 + i] = v[703] * t[12128 + i] + v[758] * t[11248 + i];
  v[764] = v[758] * v[740];
  for (int i = 0; i < 4; ++i) t[12224 + i] = v[740] * t[12128 + i] + v[758] * t[11840 + i];
  v[765] = v[363] * v[755];
  for (int i = 0; i < 4; ++i) t[12240 + i] = v[755] * t[5808 + i] + v[363] * t[12080 + i];
  for (int i = 0; i < 4; ++i) packed[1036 + i] = t[12240 + i];
  v[766] = v[765] * v[672];
  for (int i = 0; i < 12; ++i) t[12256 + i] = v[672] * t[12240 + i] + v[765] * t[10752 + i];
  v[767] = v[765] * v[363];
  for (int i = 0; i < 4; ++i) t[12272 + i] = v[363] * t[12240 + i] + v[765] * t[5808 + i];
  v[768] = v[765] * v[721];
  for (int i = 0; i < 4; ++i) t[12288 + i] = v[721] * t[12240 + i] + v[765] * t[11536 + i];
  v[769] = v[765] * v[703];
  for (int i = 0; i < 4; ++i) t[12304 + i] = v[703] * t[12240 + i] + v[765] * t[11248 + i];
  v[770] = v[765] * v[740];
  for (int i = 0; i < 4; ++i) t[12320 + i] = v[740] * t[12240 + i] + v[765] * t[11840 + i];
  v[771] = v[721] * v[755];
  for (int i = 0; i < 4; ++i) t[12336 + i] = v[755] * t[11536 + i] + v[721] * t[12080 + i];
  for (int i = 0; i < 4; ++i) packed[1040 + i] = t[12336 + i];
  v[772] = v[771] * v[672];
  for (int i = 0; i < 12; ++i) t[12352 + i] = v[672] * t[12336 + i] + v[771] * t[10752 + i];
  v[773] = v[771] * v[721];
  for (int i = 0; i < 4; ++i) t[12368 + i] = v[721] * t[12336 + i] + v[771] * t[11536 + i];
  v[774] = v[771] * v[703];
  for (int i = 0; i < 4; ++i) t[12384 + i] = v[703] * t[12336 + i] + v[771] * t[11248 + i];
  v[775] = v[771] * v[740];
  for (int i = 0; i < 4; ++i) t[12400 + i] = v[740] * t[12336 + i] + v[771] * t[11840 + i];
  v[776] = v[703] * v[755];
  for (int i = 0; i < 4; ++i) t[12416 + i] = v[755] * t[11248 + i] + v[703] * t[12080 + i];
  for (int i = 0; i < 4; ++i) packed[1044 + i] = t[12416 + i];
  v[777] = v[776] * v[672];
  for (int i = 0; i < 12; ++i) t[12432 + i] = v[672] * t[12416 + i] + v[776] * t[10752 + i];
  v[778] = v[776] * v[703];
  for (int i = 0; i < 4; ++i) t[12448 + i] = v[703] * t[12416 + i] + v[776] * t[11248 + i];
  v[779] = v[776] * v[740];
  for (int i = 0; i < 4; ++i) t[12464 + i] = v[740] * t[12416 + i] + v[776] * t[11840 + i];
  v[780] = v[740] * v[755];
  for (int i = 0; i < 4; ++i) t[12480 + i] = v[755] * t[11840 + i] + v[740] * t[12080 + i];
  for (int i = 0; i < 4; ++i) packed[1048 + i] = t[12480 + i];
  v[781] = v[780] * v[672];
  for (int i = 0; i < 12; ++i) t[12496 + i] = v[672] * t[12480 + i] + v[780] * t[10752 + i];
  v[782] = v[780] * v[740];
  for (int i = 0; i < 4; ++i) t[12512 + i] = v[740] * t[12480 + i] + v[780] * t[11840 + i];
  v[783] = v[754] - v[782];
  for (int i = 0; i < 4; ++i) t[12528 + i] = t[12064 + i] - t[12512 + i];
  for (int i = 0; i < 4; ++i) packed[1052 + i] = t[12528 + i];
  v[784] = v[664] - v[781];
  for (int i = 0; i < 12; ++i) t[12544 + i] = t[10624 + i] - t[12496 + i];
  for (int i = 0; i < 12; ++i) packed[1056 + i] = t[12544 + i];
  v[785] = v[700] - v[779];
  for (int i = 0; i < 4; ++i) t[12560 + i] = t[11200 + i] - t[12464 + i];
  for (int i = 0; i < 4; ++i) packed[1068 + i] = t[12560 + i];
  v[786] = v[737] - v[778];
  for (int i = 0; i < 4; ++i) t[12576 + i] = t[11792 + i] - t[12448 + i];
  v[787] = v[665] - v[777];
  for (int i = 0; i < 12; ++i) t[12592 + i] = t[10640 + i] - t[12432 + i];
  v[788] = v[705] - v[775];
  for (int i = 0; i < 4; ++i) t[12608 + i] = t[11280 + i] - t[12400 + i];
  for (int i = 0; i < 4; ++i) packed[1072 + i] = t[12608 + i];
  v[789] = v[725] - v[774];
  for (int i = 0; i < 4; ++i) t[12624 + i] = t[11600 + i] - t[12384 + i];
  v[790] = v[722] - v[773];
  for (int i = 0; i < 4; ++i) t[12640 + i] = t[11552 + i] - t[12368 + i];
  v[791] = v[668] - v[772];
  for (int i = 0; i < 12; ++i) t[12656 + i] = t[10688 + i] - t[12352 + i];
  v[792] = v[359] - v[770];
  for (int i = 0; i < 4; ++i) t[12672 + i] = t[5744 + i] - t[12320 + i];
  for (int i = 0; i < 4; ++i) packed[1076 + i] = t[12672 + i];
  v[793] = v[360] - v[769];
  for (int i = 0; i < 4; ++i) t[12688 + i] = t[5760 + i] - t[12304 + i];
  v[794] = v[245] - v[768];
  for (int i = 0; i < 4; ++i) t[12704 + i] = t[3920 + i] - t[12288 + i];
  v[795] = v[259] - v[767];
  for (int i = 0; i < 4; ++i) t[12720 + i] = t[4144 + i] - t[12272 + i];
  v[796] = v[667] - v[766];
  for (int i = 0; i < 16; ++i) t[12736 + i] = t[10672 + i] - t[12256 + i];
  v[797] = v[361] - v[764];
  for (int i = 0; i < 4; ++i) t[12752 + i] = t[5776 + i] - t[12224 + i];
  for (int i = 0; i < 4; ++i) packed[1080 + i] = t[12752 + i];
  v[798] = v[362] - v[763];
  for (int i = 0; i < 4; ++i) t[12768 + i] = t[5792 + i] - t[12208 + i];
  v[799] = v[243] - v[762];
  for (int i = 0; i < 4; ++i) t[12784 + i] = t[3888 + i] - t[12192 + i];
  v[800] = v[260] - v[761];
  for (int i = 0; i < 4; ++i) t[12800 + i] = t[4160 + i] - t[12176 + i];
  v[801] = v[287] - v[760];
  for (int i = 0; i < 4; ++i) t[12816 + i] = t[4592 + i] - t[12160 + i];
  v[802] = v[666] - v[759];
  for (int i = 0; i < 16; ++i) t[12832 + i] = t[10656 + i] - t[12144 + i];
  {
  static constexpr TapeNode n{TapeOp::kConstDiv, 783, -1, (0x1p+0)};
  v[803] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 803);
  for (int i = 0; i < 4; ++i) t[12848 + i] = d.a * t[12528 + i];
  for (int i = 0; i < 4; ++i) packed[1084 + i] = t[12848 + i];
  }
  v[804] = v[784] * v[803];
  for (int i = 0; i < 12; ++i) t[12864 + i] = v[803] * t[12544 + i] + v[784] * t[12848 + i];
  v[805] = v[797] * v[803];
  for (int i = 0; i < 4; ++i) t[12880 + i] = v[803] * t[12752 + i] + v[797] * t[12848 + i];
  for (int i = 0; i < 4; ++i) packed[1088 + i] = t[12880 + i];
  v[806] = v[805] * v[784];
  for (int i = 0; i < 12; ++i) t[12896 + i] = v[784] * t[12880 + i] + v[805] * t[12544 + i];
  v[807] = v[805] * v[797];
  for (int i = 0; i < 4; ++i) t[12912 + i] = v[797] * t[12880 + i] + v[805] * t[12752 + i];
  v[808] = v[805] * v[792];
  for (int i = 0; i < 4; ++i) t[12928 + i] = v[792] * t[12880 + i] + v[805] * t[12672 + i];
  v[809] = v[805] * v[788];
  for (int i = 0; i < 4; ++i) t[12944 + i] = v[788] * t[12880 + i] + v[805] * t[12608 + i];
  v[810] = v[805] * v[785];
  for (int i = 0; i < 4; ++i) t[12960 + i] = v[785] * t[12880 + i] + v[805] * t[12560 + i];
  v[811] = v[792] * v[803];
  for (int i = 0; i < 4; ++i) t[12976 + i] = v[803] * t[12672 + i] + v[792] * t[12848 + i];
  for (int i = 0; i < 4; ++i) packed[1092 + i] = t[12976 + i];
  v[812] = v[811] * v[784];
  for (int i = 0; i < 12; ++i) t[12992 + i] = v[784] * t[12976 + i] + v[811] * t[12544 + i];
  v[813] = v[811] * v[792];
  for (int i = 0; i < 4; ++i) t[13008 + i] = v[792] * t[12976 + i] + v[811] * t[12672 + i];
  v[814] = v[811] * v[788];
  for (int i = 0; i < 4; ++i) t[13024 + i] = v[788] * t[12976 + i] + v[811] * t[12608 + i];
  v[815] = v[811] * v[785];
  for (int i = 0; i < 4; ++i) t[13040 + i] = v[785] * t[12976 + i] + v[811] * t[12560 + i];
  v[816] = v[788] * v[803];
  for (int i = 0; i < 4; ++i) t[13056 + i] = v[803] * t[12608 + i] + v[788] * t[12848 + i];
  for (int i = 0; i < 4; ++i) packed[1096 + i] = t[13056 + i];
  v[817] = v[816] * v[784];
  for (int i = 0; i < 12; ++i) t[13072 + i] = v[784] * t[13056 + i] + v[816] * t[12544 + i];
  v[818] = v[816] * v[788];
  for (int i = 0; i < 4; ++i) t[13088 + i] = v[788] * t[13056 + i] + v[816] * t[12608 + i];
  v[819] = v[816] * v[785];
  for (int i = 0; i < 4; ++i) t[13104 + i] = v[785] * t[13056 + i] + v[816] * t[12560 + i];
  v[820] = v[785] * v[803];
  for (int i = 0; i < 4; ++i) t[13120 + i] = v[803] * t[12560 + i] + v[785] * t[12848 + i];
  for (int i = 0; i < 4; ++i) packed[1100 + i] = t[13120 + i];
  v[821] = v[820] * v[784];
  for (int i = 0; i < 12; ++i) t[13136 + i] = v[784] * t[13120 + i] + v[820] * t[12544 + i];
  v[822] = v[820] * v[785];
  for (int i = 0; i < 4; ++i) t[13152 + i] = v[785] * t[13120 + i] + v[820] * t[12560 + i];
  v[823] = v[786] - v[822];
  for (int i = 0; i < 4; ++i) t[13168 + i] = t[12576 + i] - t[13152 + i];
  for (int i = 0; i < 4; ++i) packed[1104 + i] = t[13168 + i];
  v[824] = v[787] - v[821];
  for (int i = 0; i < 12; ++i) t[13184 + i] = t[12592 + i] - t[13136 + i];
  for (int i = 0; i < 12; ++i) packed[1108 + i] = t[13184 + i];
  v[825] = v[789] - v[819];
  for (int i = 0; i < 4; ++i) t[13200 + i] = t[12624 + i] - t[13104 + i];
  for (int i = 0; i < 4; ++i) packed[1120 + i] = t[13200 + i];
  v[826] = v[790] - v[818];
  for (int i = 0; i < 4; ++i) t[13216 + i] = t[12640 + i] - t[13088 + i];
  v[827] = v[791] - v[817];
  for (int i = 0; i < 12; ++i) t[13232 + i] = t[12656 + i] - t[13072 + i];
  v[828] = v[793] - v[815];
  for (int i = 0; i < 4; ++i) t[13248 + i] = t[12688 + i] - t[13040 + i];
  for (int i = 0; i < 4; ++i) packed[1124 + i] = t[13248 + i];
  v[829] = v[794] - v[814];
  for (int i = 0; i < 4; ++i) t[13264 + i] = t[12704 + i] - t[13024 + i];
  v[830] = v[795] - v[813];
  for (int i = 0; i < 4; ++i) t[13280 + i] = t[12720 + i] - t[13008 + i];
  v[831] = v[796] - v[812];
  for (int i = 0; i < 16; ++i) t[13296 + i] = t[12736 + i] - t[12992 + i];
  v[832] = v[798] - v[810];
  for (int i = 0; i < 4; ++i) t[13312 + i] = t[12768 + i] - t[12960 + i];
  for (int i = 0; i < 4; ++i) packed[1128 + i] = t[13312 + i];
  v[833] = v[799] - v[809];
  for (int i = 0; i < 4; ++i) t[13328 + i] = t[12784 + i] - t[12944 + i];
  v[834] = v[800] - v[808];
  for (int i = 0; i < 4; ++i) t[13344 + i] = t[12800 + i] - t[12928 + i];
  v[835] = v[801] - v[807];
  for (int i = 0; i < 4; ++i) t[13360 + i] = t[12816 + i] - t[12912 + i];
  v[836] = v[802] - v[806];
  for (int i = 0; i < 16; ++i) t[13376 + i] = t[12832 + i] - t[12896 + i];
  {
  static constexpr TapeNode n{TapeOp::kConstDiv, 823, -1, (0x1p+0)};
  v[837] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 837);
  for (int i = 0; i < 4; ++i) t[13392 + i] = d.a * t[13168 + i];
  for (int i = 0; i < 4; ++i) packed[1132 + i] = t[13392 + i];
  }
  v[838] = v[824] * v[837];
  for (int i = 0; i < 12; ++i) t[13408 + i] = v[837] * t[13184 + i] + v[824] * t[13392 + i];
  v[839] = v[832] * v[837];
  for (int i = 0; i < 4; ++i) t[13424 + i] = v[837] * t[13312 + i] + v[832] * t[13392 + i];
  for (int i = 0; i < 4; ++i) packed[1136 + i] = t[13424 + i];
  v[840] = v[839] * v[824];
  for (int i = 0; i < 12; ++i) t[13440 + i] = v[824] * t[13424 + i] + v[839] * t[13184 + i];
  v[841] = v[839] * v[832];
  for (int i = 0; i < 4; ++i) t[13456 + i] = v[832] * t[13424 + i] + v[839] * t[13312 + i];
  v[842] = v[839] * v[828];
  for (int i = 0; i < 4; ++i) t[13472 + i] = v[828] * t[13424 + i] + v[839] * t[13248 + i];
  v[843] = v[839] * v[825];
  for (int i = 0; i < 4; ++i) t[13488 + i] = v[825] * t[13424 + i] + v[839] * t[13200 + i];
  v[844] = v[828] * v[837];
  for (int i = 0; i < 4; ++i) t[13504 + i] = v[837] * t[13248 + i] + v[828] * t[13392 + i];
  for (int i = 0; i < 4; ++i) packed[1140 + i] = t[13504 + i];
  v[845] = v[844] * v[824];
  for (int i = 0; i < 12; ++i) t[13520 + i] = v[824] * t[13504 + i] + v[844] * t[13184 + i];
  v[846] = v[844] * v[828];
  for (int i = 0; i < 4; ++i) t[13536 + i] = v[828] * t[13504 + i] + v[844] * t[13248 + i];
  v[847] = v[844] * v[825];
  for (int i = 0; i < 4; ++i) t[13552 + i] = v[825] * t[13504 + i] + v[844] * t[13200 + i];
  v[848] = v[825] * v[837];
  for (int i = 0; i < 4; ++i) t[13568 + i] = v[837] * t[13200 + i] + v[825] * t[13392 + i];
  for (int i = 0; i < 4; ++i) packed[1144 + i] = t[13568 + i];
  v[849] = v[848] * v[824];
  for (int i = 0; i < 12; ++i) t[13584 + i] = v[824] * t[13568 + i] + v[848] * t[13184 + i];
  v[850] = v[848] * v[825];
  for (int i = 0; i < 4; ++i) t[13600 + i] = v[825] * t[13568 + i] + v[848] * t[13200 + i];
  v[851] = v[826] - v[850];
  for (int i = 0; i < 4; ++i) t[13616 + i] = t[13216 + i] - t[13600 + i];
  for (int i = 0; i < 4; ++i) packed[1148 + i] = t[13616 + i];
  v[852] = v[827] - v[849];
  for (int i = 0; i < 12; ++i) t[13632 + i] = t[13232 + i] - t[13584 + i];
  for (int i = 0; i < 12; ++i) packed[1152 + i] = t[13632 + i];
  v[853] = v[829] - v[847];
  for (int i = 0; i < 4; ++i) t[13648 + i] = t[13264 + i] - t[13552 + i];
  for (int i = 0; i < 4; ++i) packed[1164 + i] = t[13648 + i];
  v[854] = v[830] - v[846];
  for (int i = 0; i < 4; ++i) t[13664 + i] = t[13280 + i] - t[13536 + i];
  v[855] = v[831] - v[845];
  for (int i = 0; i < 16; ++i) t[13680 + i] = t[13296 + i] - t[13520 + i];
  v[856] = v[833] - v[843];
  for (int i = 0; i < 4; ++i) t[13696 + i] = t[13328 + i] - t[13488 + i];
  for (int i = 0; i < 4; ++i) packed[1168 + i] = t[13696 + i];
  v[857] = v[834] - v[842];
  for (int i = 0; i < 4; ++i) t[13712 + i] = t[13344 + i] - t[13472 + i];
  v[858] = v[835] - v[841];
  for (int i = 0; i < 4; ++i) t[13728 + i] = t[13360 + i] - t[13456 + i];
  v[859] = v[836] - v[840];
  for (int i = 0; i < 16; ++i) t[13744 + i] = t[13376 + i] - t[13440 + i];
  {
  static constexpr TapeNode n{TapeOp::kConstDiv, 851, -1, (0x1p+0)};
  v[860] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 860);
  for (int i = 0; i < 4; ++i) t[13760 + i] = d.a * t[13616 + i];
  for (int i = 0; i < 4; ++i) packed[1172 + i] = t[13760 + i];
  }
  v[861] = v[852] * v[860];
  for (int i = 0; i < 12; ++i) t[13776 + i] = v[860] * t[13632 + i] + v[852] * t[13760 + i];
  v[862] = v[856] * v[860];
  for (int i = 0; i < 4; ++i) t[13792 + i] = v[860] * t[13696 + i] + v[856] * t[13760 + i];
  for (int i = 0; i < 4; ++i) packed[1176 + i] = t[13792 + i];
  v[863] = v[862] * v[852];
  for (int i = 0; i < 12; ++i) t[13808 + i] = v[852] * t[13792 + i] + v[862] * t[13632 + i];
  v[864] = v[862] * v[856];
  for (int i = 0; i < 4; ++i) t[13824 + i] = v[856] * t[13792 + i] + v[862] * t[13696 + i];
  v[865] = v[862] * v[853];
  for (int i = 0; i < 4; ++i) t[13840 + i] = v[853] * t[13792 + i] + v[862] * t[13648 + i];
  v[866] = v[853] * v[860];
  for (int i = 0; i < 4; ++i) t[13856 + i] = v[860] * t[13648 + i] + v[853] * t[13760 + i];
  for (int i = 0; i < 4; ++i) packed[1180 + i] = t[13856 + i];
  v[867] = v[866] * v[852];
  for (int i = 0; i < 12; ++i) t[13872 + i] = v[852] * t[13856 + i] + v[866] * t[13632 + i];
  v[868] = v[866] * v[853];
  for (int i = 0; i < 4; ++i) t[13888 + i] = v[853] * t[13856 + i] + v[866] * t[13648 + i];
  v[869] = v[854] - v[868];
  for (int i = 0; i < 4; ++i) t[13904 + i] = t[13664 + i] - t[13888 + i];
  for (int i = 0; i < 4; ++i) packed[1184 + i] = t[13904 + i];
  v[870] = v[855] - v[867];
  for (int i = 0; i < 16; ++i) t[13920 + i] = t[13680 + i] - t[13872 + i];
  for (int i = 0; i < 16; ++i) packed[1188 + i] = t[13920 + i];
  v[871] = v[857] - v[865];
  for (int i = 0; i < 4; ++i) t[13936 + i] = t[13712 + i] - t[13840 + i];
  for (int i = 0; i < 4; ++i) packed[1204 + i] = t[13936 + i];
  v[872] = v[858] - v[864];
  for (int i = 0; i < 4; ++i) t[13952 + i] = t[13728 + i] - t[13824 + i];
  v[873] = v[859] - v[863];
  for (int i = 0; i < 16; ++i) t[13968 + i] = t[13744 + i] - t[13808 + i];
  {
  static constexpr TapeNode n{TapeOp::kConstDiv, 869, -1, (0x1p+0)};
  v[874] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 874);
  for (int i = 0; i < 4; ++i) t[13984 + i] = d.a * t[13904 + i];
  for (int i = 0; i < 4; ++i) packed[1208 + i] = t[13984 + i];
  }
  v[875] = v[870] * v[874];
  for (int i = 0; i < 16; ++i) t[14000 + i] = v[874] * t[13920 + i] + v[870] * t[13984 + i];
  v[876] = v[871] * v[874];
  for (int i = 0; i < 4; ++i) t[14016 + i] = v[874] * t[13936 + i] + v[871] * t[13984 + i];
  for (int i = 0; i < 4; ++i) packed[1212 + i] = t[14016 + i];
  v[877] = v[876] * v[870];
  for (int i = 0; i < 16; ++i) t[14032 + i] = v[870] * t[14016 + i] + v[876] * t[13920 + i];
  v[878] = v[876] * v[871];
  for (int i = 0; i < 4; ++i) t[14048 + i] = v[871] * t[14016 + i] + v[876] * t[13936 + i];
  v[879] = v[872] - v[878];
  for (int i = 0; i < 4; ++i) t[14064 + i] = t[13952 + i] - t[14048 + i];
  for (int i = 0; i < 4; ++i) packed[1216 + i] = t[14064 + i];
  v[880] = v[873] - v[877];
  for (int i = 0; i < 16; ++i) t[14080 + i] = t[13968 + i] - t[14032 + i];
  for (int i = 0; i < 16; ++i) packed[1220 + i] = t[14080 + i];
  {
  static constexpr TapeNode n{TapeOp::kConstDiv, 879, -1, (0x1p+0)};
  v[881] = tape_value(n, v);
  const TapePartials d = tape_partials(n, v, 881);
  for (int i = 0; i < 4; ++i) t[14096 + i] = d.a * t[14064 + i];
  for (int i = 0; i < 4; ++i) packed[1236 + i] = t[14096 + i];
  }
  v[882] = v[880] * v[881];
  for (int i = 0; i < 16; ++i) t[14112 + i] = v[881] * t[14080 + i] + v[880] * t[14096 + i];
  for (int i = 0; i < 16; ++i) packed[1240 + i] = t[14112 + i];
  v[883] = v[758] * v[882];
  for (int i = 0; i < 16; ++i) t[14128 + i] = v[882] * t[12128 + i] + v[758] * t[14112 + i];
  v[884] = v[805] * v[882];
  for (int i = 0; i < 16; ++i) t[14144 + i] = v[882] * t[12880 + i] + v[805] * t[14112 + i];
  v[885] = v[839] * v[882];
  for (int i = 0; i < 16; ++i) t[14160 + i] = v[882] * t[13424 + i] + v[839] * t[14112 + i];
  v[886] = v[862] * v[882];
  for (int i = 0; i < 16; ++i) t[14176 + i] = v[882] * t[13792 + i] + v[862] * t[14112 + i];
  v[887] = v[876] * v[882];
  for (int i = 0; i < 16; ++i) t[14192 + i] = v[882] * t[14016 + i] + v[876] * t[14112 + i];
  v[888] = v[875] - v[887];
  for (int i = 0; i < 16; ++i) t[14208 + i] = t[14000 + i] - t[14192 + i];
  for (int i = 0; i < 16; ++i) packed[1256 + i] = t[14208 + i];
  v[889] = v[765] * v[888];
  for (int i = 0; i < 16; ++i) t[14224 + i] = v[888] * t[12240 + i] + v[765] * t[14208 + i];
  v[890] = v[811] * v[888];
  for (int i = 0; i < 16; ++i) t[14240 + i] = v[888] * t[12976 + i] + v[811] * t[14208 + i];
  v[891] = v[844] * v[888];
  for (int i = 0; i < 16; ++i) t[14256 + i] = v[888] * t[13504 + i] + v[844] * t[14208 + i];
  v[892] = v[866] * v[888];
  for (int i = 0; i < 16; ++i) t[14272 + i] = v[888] * t[13856 + i] + v[866] * t[14208 + i];
  v[893] = v[861] - v[892];
  for (int i = 0; i < 16; ++i) t[14288 + i] = t[13776 + i] - t[14272 + i];
  v[894] = v[893] - v[886];
  for (int i = 0; i < 16; ++i) t[14304 + i] = t[14288 + i] - t[14176 + i];
  for (int i = 0; i < 16; ++i) packed[1272 + i] = t[14304 + i];
  v[895] = v[771] * v[894];
  for (int i = 0; i < 16; ++i) t[14320 + i] = v[894] * t[12336 + i] + v[771] * t[14304 + i];
  v[896] = v[816] * v[894];
  for (int i = 0; i < 16; ++i) t[14336 + i] = v[894] * t[13056 + i] + v[816] * t[14304 + i];
  v[897] = v[848] * v[894];
  for (int i = 0; i < 16; ++i) t[14352 + i] = v[894] * t[13568 + i] + v[848] * t[14304 + i];
  v[898] = v[838] - v[897];
  for (int i = 0; i < 16; ++i) t[14368 + i] = t[13408 + i] - t[14352 + i];
  v[899] = v[898] - v[891];
  for (int i = 0; i < 16; ++i) t[14384 + i] = t[14368 + i] - t[14256 + i];
  v[900] = v[899] - v[885];
  for (int i = 0; i < 16; ++i) t[14400 + i] = t[14384 + i] - t[14160 + i];
  for (int i = 0; i < 16; ++i) packed[1288 + i] = t[14400 + i];
  v[901] = v[776] * v[900];
  for (int i = 0; i < 16; ++i) t[14416 + i] = v[900] * t[12416 + i] + v[776] * t[14400 + i];
  v[902] = v[820] * v[900];
  for (int i = 0; i < 16; ++i) t[14432 + i] = v[900] * t[13120 + i] + v[820] * t[14400 + i];
  v[903] = v[37] + v[900];
  for (int i = 0; i < 16; ++i) t[14448 + i] = t[592 + i] + t[14400 + i];
  v[904] = v[804] - v[902];
  for (int i = 0; i < 16; ++i) t[14464 + i] = t[12864 + i] - t[14432 + i];
  v[905] = v[904] - v[896];
  for (int i = 0; i < 16; ++i) t[14480 + i] = t[14464 + i] - t[14336 + i];
  v[906] = v[905] - v[890];
  for (int i = 0; i < 16; ++i) t[14496 + i] = t[14480 + i] - t[14240 + i];
  v[907] = v[906] - v[884];
  for (int i = 0; i < 16; ++i) t[14512 + i] = t[14496 + i] - t[14144 + i];
  for (int i = 0; i < 16; ++i) packed[1304 + i] = t[14512 + i];
  v[908] = v[122] + v[907];
  for (int i = 0; i < 16; ++i) t[14528 + i] = t[1952 + i] + t[14512 + i];
  for (int i = 0; i < 16; ++i) packed[1320 + i] = t[14528 + i];
  v[909] = v[22] * v[908];
  for (int i = 0; i < 16; ++i) t[14544 + i] = v[908] * t[352 + i] + v[22] * t[14528 + i];
  v[910] = v[17] * v[908];
  for (int i = 0; i < 16; ++i) t[14560 + i] = v[908] * t[272 + i] + v[17] * t[14528 + i];
  v[911] = v[780] * v[907];
  for (int i = 0; i < 16; ++i) t[14576 + i] = v[907] * t[12480 + i] + v[780] * t[14512 + i];
  v[912] = v[757] - v[911];
  for (int i = 0; i < 16; ++i) t[14592 + i] = t[12112 + i] - t[14576 + i];
  v[913] = v[912] - v[901];
  for (int i = 0; i < 16; ++i) t[14608 + i] = t[14592 + i] - t[14416 + i];
  v[914] = v[913] - v[895];
  for (int i = 0; i < 16; ++i) t[14624 + i] = t[14608 + i] - t[14320 + i];
  v[915] = v[914] - v[889];
  for (int i = 0; i < 16; ++i) t[14640 + i] = t[14624 + i] - t[14224 + i];
  v[916] = v[915] - v[883];
  for (int i = 0; i < 16; ++i) t[14656 + i] = t[14640 + i] - t[14128 + i];
  v[917] = v[215] + v[916];
  for (int i = 0; i < 16; ++i) t[14672 + i] = t[3440 + i] + t[14656 + i];
  for (int i = 0; i < 16; ++i) packed[1336 + i] = t[14672 + i];
  v[918] = v[17] * v[917];
  for (int i = 0; i < 16; ++i) t[14688 + i] = v[917] * t[272 + i] + v[17] * t[14672 + i];
  v[919] = v[22] * v[917];
  for (int i = 0; i < 16; ++i) t[14704 + i] = v[917] * t[352 + i] + v[22] * t[14672 + i];
  v[920] = v[918] + v[909];
  for (int i = 0; i < 16; ++i) t[14720 + i] = t[14688 + i] + t[14544 + i];
  v[921] = v[919] - v[910];
  for (int i = 0; i < 16; ++i) t[14736 + i] = t[14704 + i] - t[14560 + i];
  for (int i = 0; i < 16; ++i) packed[1352 + i] = t[14736 + i];
  v[922] = v[921] * v[756];
  for (int i = 0; i < 16; ++i) t[14752 + i] = v[756] * t[14736 + i] + v[921] * t[12096 + i];
  for (int i = 0; i < 16; ++i) packed[1368 + i] = t[14752 + i];
  v[923] = v[16] * v[922];
  for (int i = 0; i < 16; ++i) t[14768 + i] = v[922] * t[256 + i] + v[16] * t[14752 + i];
  v[924] = v[903] - v[923];
  for (int i = 0; i < 16; ++i) t[14784 + i] = t[14448 + i] - t[14768 + i];
}

DCOL_VECTOR_CLONES void hessian(const double* __restrict v, const double* __restrict packed, const double* __restrict weights, double* __restrict abar, double* __restrict half) {
  for (int k = 0; k < 925; ++k) abar[k] = 0.0;
  for (int i = 0; i < 256; ++i) half[i] = 0.0;
  abar[9] += weights[0];
  abar[8] += weights[1];
  abar[7] += weights[2];
  abar[6] += weights[3];
  abar[5] += weights[4];
  abar[4] += weights[5];
  abar[922] += weights[6];
  abar[920] += weights[7];
  abar[924] += weights[8];
  abar[894] += weights[9];
  abar[888] += weights[10];
  abar[882] += weights[11];
  if (const double az = abar[924]; az != 0.0) {
    abar[903] += az;
    abar[923] -= az;
  }
  if (const double az = abar[923]; az != 0.0) {
    abar[16] += az * v[922];
    abar[922] += az * v[16];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 4; ++i) {
        const double si = s * packed[44 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1368 + j];
      }
    }
    }
  }
  if (const double az = abar[922]; az != 0.0) {
    abar[921] += az * v[756];
    abar[756] += az * v[921];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 14; ++i) {
        const double si = s * packed[1352 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1028 + j];
      }
    }
    }
  }
  if (const double az = abar[921]; az != 0.0) {
    abar[919] += az;
    abar[910] -= az;
  }
  if (const double az = abar[920]; az != 0.0) {
    abar[918] += az;
    abar[909] += az;
  }
  if (const double az = abar[919]; az != 0.0) {
    abar[22] += az * v[917];
    abar[917] += az * v[22];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 5; i < 6; ++i) {
        const double si = s * packed[56 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1336 + j];
      }
    }
    }
  }
  if (const double az = abar[918]; az != 0.0) {
    abar[17] += az * v[917];
    abar[917] += az * v[17];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 5; i < 6; ++i) {
        const double si = s * packed[44 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1336 + j];
      }
    }
    }
  }
  if (const double az = abar[917]; az != 0.0) {
    abar[215] += az;
    abar[916] += az;
  }
  if (const double az = abar[916]; az != 0.0) {
    abar[915] += az;
    abar[883] -= az;
  }
  if (const double az = abar[915]; az != 0.0) {
    abar[914] += az;
    abar[889] -= az;
  }
  if (const double az = abar[914]; az != 0.0) {
    abar[913] += az;
    abar[895] -= az;
  }
  if (const double az = abar[913]; az != 0.0) {
    abar[912] += az;
    abar[901] -= az;
  }
  if (const double az = abar[912]; az != 0.0) {
    abar[757] += az;
    abar[911] -= az;
  }
  if (const double az = abar[911]; az != 0.0) {
    abar[780] += az * v[907];
    abar[907] += az * v[780];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1048 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1304 + j];
      }
    }
    }
  }
  if (const double az = abar[910]; az != 0.0) {
    abar[17] += az * v[908];
    abar[908] += az * v[17];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 5; i < 6; ++i) {
        const double si = s * packed[44 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1320 + j];
      }
    }
    }
  }
  if (const double az = abar[909]; az != 0.0) {
    abar[22] += az * v[908];
    abar[908] += az * v[22];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 5; i < 6; ++i) {
        const double si = s * packed[56 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1320 + j];
      }
    }
    }
  }
  if (const double az = abar[908]; az != 0.0) {
    abar[122] += az;
    abar[907] += az;
  }
  if (const double az = abar[907]; az != 0.0) {
    abar[906] += az;
    abar[884] -= az;
  }
  if (const double az = abar[906]; az != 0.0) {
    abar[905] += az;
    abar[890] -= az;
  }
  if (const double az = abar[905]; az != 0.0) {
    abar[904] += az;
    abar[896] -= az;
  }
  if (const double az = abar[904]; az != 0.0) {
    abar[804] += az;
    abar[902] -= az;
  }
  if (const double az = abar[903]; az != 0.0) {
    abar[37] += az;
    abar[900] += az;
  }
  if (const double az = abar[902]; az != 0.0) {
    abar[820] += az * v[900];
    abar[900] += az * v[820];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1100 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1288 + j];
      }
    }
    }
  }
  if (const double az = abar[901]; az != 0.0) {
    abar[776] += az * v[900];
    abar[900] += az * v[776];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1044 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1288 + j];
      }
    }
    }
  }
  if (const double az = abar[900]; az != 0.0) {
    abar[899] += az;
    abar[885] -= az;
  }
  if (const double az = abar[899]; az != 0.0) {
    abar[898] += az;
    abar[891] -= az;
  }
  if (const double az = abar[898]; az != 0.0) {
    abar[838] += az;
    abar[897] -= az;
  }
  if (const double az = abar[897]; az != 0.0) {
    abar[848] += az * v[894];
    abar[894] += az * v[848];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1144 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1272 + j];
      }
    }
    }
  }
  if (const double az = abar[896]; az != 0.0) {
    abar[816] += az * v[894];
    abar[894] += az * v[816];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1096 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1272 + j];
      }
    }
    }
  }
  if (const double az = abar[895]; az != 0.0) {
    abar[771] += az * v[894];
    abar[894] += az * v[771];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1040 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1272 + j];
      }
    }
    }
  }
  if (const double az = abar[894]; az != 0.0) {
    abar[893] += az;
    abar[886] -= az;
  }
  if (const double az = abar[893]; az != 0.0) {
    abar[861] += az;
    abar[892] -= az;
  }
  if (const double az = abar[892]; az != 0.0) {
    abar[866] += az * v[888];
    abar[888] += az * v[866];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1180 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1256 + j];
      }
    }
    }
  }
  if (const double az = abar[891]; az != 0.0) {
    abar[844] += az * v[888];
    abar[888] += az * v[844];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1140 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1256 + j];
      }
    }
    }
  }
  if (const double az = abar[890]; az != 0.0) {
    abar[811] += az * v[888];
    abar[888] += az * v[811];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1092 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1256 + j];
      }
    }
    }
  }
  if (const double az = abar[889]; az != 0.0) {
    abar[765] += az * v[888];
    abar[888] += az * v[765];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1036 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1256 + j];
      }
    }
    }
  }
  if (const double az = abar[888]; az != 0.0) {
    abar[875] += az;
    abar[887] -= az;
  }
  if (const double az = abar[887]; az != 0.0) {
    abar[876] += az * v[882];
    abar[882] += az * v[876];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1212 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1240 + j];
      }
    }
    }
  }
  if (const double az = abar[886]; az != 0.0) {
    abar[862] += az * v[882];
    abar[882] += az * v[862];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1176 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1240 + j];
      }
    }
    }
  }
  if (const double az = abar[885]; az != 0.0) {
    abar[839] += az * v[882];
    abar[882] += az * v[839];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1136 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1240 + j];
      }
    }
    }
  }
  if (const double az = abar[884]; az != 0.0) {
    abar[805] += az * v[882];
    abar[882] += az * v[805];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1088 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1240 + j];
      }
    }
    }
  }
  if (const double az = abar[883]; az != 0.0) {
    abar[758] += az * v[882];
    abar[882] += az * v[758];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1032 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1240 + j];
      }
    }
    }
  }
  if (const double az = abar[882]; az != 0.0) {
    abar[880] += az * v[881];
    abar[881] += az * v[880];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 14; ++i) {
        const double si = s * packed[1220 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1236 + j];
      }
    }
    }
  }
  if (const double az = abar[881]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kConstDiv, 879, -1, (0x1p+0)};
    const TapePartials d = tape_partials(n, v, 881);
    abar[879] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1216 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1216 + j];
      }
    }
    }
  }
  if (const double az = abar[880]; az != 0.0) {
    abar[873] += az;
    abar[877] -= az;
  }
  if (const double az = abar[879]; az != 0.0) {
    abar[872] += az;
    abar[878] -= az;
  }
  if (const double az = abar[878]; az != 0.0) {
    abar[876] += az * v[871];
    abar[871] += az * v[876];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1212 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1204 + j];
      }
    }
    }
  }
  if (const double az = abar[877]; az != 0.0) {
    abar[876] += az * v[870];
    abar[870] += az * v[876];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1212 + i];
        for (int j = 0; j < 16; ++j) half[i * 16 + j] += si * packed[1188 + j];
      }
    }
    }
  }
  if (const double az = abar[876]; az != 0.0) {
    abar[871] += az * v[874];
    abar[874] += az * v[871];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1204 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1208 + j];
      }
    }
    }
  }
  if (const double az = abar[875]; az != 0.0) {
    abar[870] += az * v[874];
    abar[874] += az * v[870];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 13; ++i) {
        const double si = s * packed[1188 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1208 + j];
      }
    }
    }
  }
  if (const double az = abar[874]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kConstDiv, 869, -1, (0x1p+0)};
    const TapePartials d = tape_partials(n, v, 874);
    abar[869] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1184 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1184 + j];
      }
    }
    }
  }
  if (const double az = abar[873]; az != 0.0) {
    abar[859] += az;
    abar[863] -= az;
  }
  if (const double az = abar[872]; az != 0.0) {
    abar[858] += az;
    abar[864] -= az;
  }
  if (const double az = abar[871]; az != 0.0) {
    abar[857] += az;
    abar[865] -= az;
  }
  if (const double az = abar[870]; az != 0.0) {
    abar[855] += az;
    abar[867] -= az;
  }
  if (const double az = abar[869]; az != 0.0) {
    abar[854] += az;
    abar[868] -= az;
  }
  if (const double az = abar[868]; az != 0.0) {
    abar[866] += az * v[853];
    abar[853] += az * v[866];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1180 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1164 + j];
      }
    }
    }
  }
  if (const double az = abar[867]; az != 0.0) {
    abar[866] += az * v[852];
    abar[852] += az * v[866];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1180 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[1152 + j];
      }
    }
    }
  }
  if (const double az = abar[866]; az != 0.0) {
    abar[853] += az * v[860];
    abar[860] += az * v[853];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1164 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1172 + j];
      }
    }
    }
  }
  if (const double az = abar[865]; az != 0.0) {
    abar[862] += az * v[853];
    abar[853] += az * v[862];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1176 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1164 + j];
      }
    }
    }
  }
  if (const double az = abar[864]; az != 0.0) {
    abar[862] += az * v[856];
    abar[856] += az * v[862];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1176 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1168 + j];
      }
    }
    }
  }
  if (const double az = abar[863]; az != 0.0) {
    abar[862] += az * v[852];
    abar[852] += az * v[862];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1176 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[1152 + j];
      }
    }
    }
  }
  if (const double az = abar[862]; az != 0.0) {
    abar[856] += az * v[860];
    abar[860] += az * v[856];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1168 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1172 + j];
      }
    }
    }
  }
  if (const double az = abar[861]; az != 0.0) {
    abar[852] += az * v[860];
    abar[860] += az * v[852];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 12; ++i) {
        const double si = s * packed[1152 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1172 + j];
      }
    }
    }
  }
  if (const double az = abar[860]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kConstDiv, 851, -1, (0x1p+0)};
    const TapePartials d = tape_partials(n, v, 860);
    abar[851] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1148 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1148 + j];
      }
    }
    }
  }
  if (const double az = abar[859]; az != 0.0) {
    abar[836] += az;
    abar[840] -= az;
  }
  if (const double az = abar[858]; az != 0.0) {
    abar[835] += az;
    abar[841] -= az;
  }
  if (const double az = abar[857]; az != 0.0) {
    abar[834] += az;
    abar[842] -= az;
  }
  if (const double az = abar[856]; az != 0.0) {
    abar[833] += az;
    abar[843] -= az;
  }
  if (const double az = abar[855]; az != 0.0) {
    abar[831] += az;
    abar[845] -= az;
  }
  if (const double az = abar[854]; az != 0.0) {
    abar[830] += az;
    abar[846] -= az;
  }
  if (const double az = abar[853]; az != 0.0) {
    abar[829] += az;
    abar[847] -= az;
  }
  if (const double az = abar[852]; az != 0.0) {
    abar[827] += az;
    abar[849] -= az;
  }
  if (const double az = abar[851]; az != 0.0) {
    abar[826] += az;
    abar[850] -= az;
  }
  if (const double az = abar[850]; az != 0.0) {
    abar[848] += az * v[825];
    abar[825] += az * v[848];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1144 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1120 + j];
      }
    }
    }
  }
  if (const double az = abar[849]; az != 0.0) {
    abar[848] += az * v[824];
    abar[824] += az * v[848];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1144 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[1108 + j];
      }
    }
    }
  }
  if (const double az = abar[848]; az != 0.0) {
    abar[825] += az * v[837];
    abar[837] += az * v[825];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1120 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1132 + j];
      }
    }
    }
  }
  if (const double az = abar[847]; az != 0.0) {
    abar[844] += az * v[825];
    abar[825] += az * v[844];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1140 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1120 + j];
      }
    }
    }
  }
  if (const double az = abar[846]; az != 0.0) {
    abar[844] += az * v[828];
    abar[828] += az * v[844];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1140 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1124 + j];
      }
    }
    }
  }
  if (const double az = abar[845]; az != 0.0) {
    abar[844] += az * v[824];
    abar[824] += az * v[844];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1140 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[1108 + j];
      }
    }
    }
  }
  if (const double az = abar[844]; az != 0.0) {
    abar[828] += az * v[837];
    abar[837] += az * v[828];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1124 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1132 + j];
      }
    }
    }
  }
  if (const double az = abar[843]; az != 0.0) {
    abar[839] += az * v[825];
    abar[825] += az * v[839];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1136 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1120 + j];
      }
    }
    }
  }
  if (const double az = abar[842]; az != 0.0) {
    abar[839] += az * v[828];
    abar[828] += az * v[839];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1136 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1124 + j];
      }
    }
    }
  }
  if (const double az = abar[841]; az != 0.0) {
    abar[839] += az * v[832];
    abar[832] += az * v[839];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1136 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1128 + j];
      }
    }
    }
  }
  if (const double az = abar[840]; az != 0.0) {
    abar[839] += az * v[824];
    abar[824] += az * v[839];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1136 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[1108 + j];
      }
    }
    }
  }
  if (const double az = abar[839]; az != 0.0) {
    abar[832] += az * v[837];
    abar[837] += az * v[832];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1128 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1132 + j];
      }
    }
    }
  }
  if (const double az = abar[838]; az != 0.0) {
    abar[824] += az * v[837];
    abar[837] += az * v[824];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 11; ++i) {
        const double si = s * packed[1108 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1132 + j];
      }
    }
    }
  }
  if (const double az = abar[837]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kConstDiv, 823, -1, (0x1p+0)};
    const TapePartials d = tape_partials(n, v, 837);
    abar[823] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1104 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1104 + j];
      }
    }
    }
  }
  if (const double az = abar[836]; az != 0.0) {
    abar[802] += az;
    abar[806] -= az;
  }
  if (const double az = abar[835]; az != 0.0) {
    abar[801] += az;
    abar[807] -= az;
  }
  if (const double az = abar[834]; az != 0.0) {
    abar[800] += az;
    abar[808] -= az;
  }
  if (const double az = abar[833]; az != 0.0) {
    abar[799] += az;
    abar[809] -= az;
  }
  if (const double az = abar[832]; az != 0.0) {
    abar[798] += az;
    abar[810] -= az;
  }
  if (const double az = abar[831]; az != 0.0) {
    abar[796] += az;
    abar[812] -= az;
  }
  if (const double az = abar[830]; az != 0.0) {
    abar[795] += az;
    abar[813] -= az;
  }
  if (const double az = abar[829]; az != 0.0) {
    abar[794] += az;
    abar[814] -= az;
  }
  if (const double az = abar[828]; az != 0.0) {
    abar[793] += az;
    abar[815] -= az;
  }
  if (const double az = abar[827]; az != 0.0) {
    abar[791] += az;
    abar[817] -= az;
  }
  if (const double az = abar[826]; az != 0.0) {
    abar[790] += az;
    abar[818] -= az;
  }
  if (const double az = abar[825]; az != 0.0) {
    abar[789] += az;
    abar[819] -= az;
  }
  if (const double az = abar[824]; az != 0.0) {
    abar[787] += az;
    abar[821] -= az;
  }
  if (const double az = abar[823]; az != 0.0) {
    abar[786] += az;
    abar[822] -= az;
  }
  if (const double az = abar[822]; az != 0.0) {
    abar[820] += az * v[785];
    abar[785] += az * v[820];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1100 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1068 + j];
      }
    }
    }
  }
  if (const double az = abar[821]; az != 0.0) {
    abar[820] += az * v[784];
    abar[784] += az * v[820];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1100 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[1056 + j];
      }
    }
    }
  }
  if (const double az = abar[820]; az != 0.0) {
    abar[785] += az * v[803];
    abar[803] += az * v[785];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1068 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1084 + j];
      }
    }
    }
  }
  if (const double az = abar[819]; az != 0.0) {
    abar[816] += az * v[785];
    abar[785] += az * v[816];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1096 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1068 + j];
      }
    }
    }
  }
  if (const double az = abar[818]; az != 0.0) {
    abar[816] += az * v[788];
    abar[788] += az * v[816];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1096 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1072 + j];
      }
    }
    }
  }
  if (const double az = abar[817]; az != 0.0) {
    abar[816] += az * v[784];
    abar[784] += az * v[816];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1096 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[1056 + j];
      }
    }
    }
  }
  if (const double az = abar[816]; az != 0.0) {
    abar[788] += az * v[803];
    abar[803] += az * v[788];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1072 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1084 + j];
      }
    }
    }
  }
  if (const double az = abar[815]; az != 0.0) {
    abar[811] += az * v[785];
    abar[785] += az * v[811];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1092 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1068 + j];
      }
    }
    }
  }
  if (const double az = abar[814]; az != 0.0) {
    abar[811] += az * v[788];
    abar[788] += az * v[811];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1092 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1072 + j];
      }
    }
    }
  }
  if (const double az = abar[813]; az != 0.0) {
    abar[811] += az * v[792];
    abar[792] += az * v[811];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1092 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1076 + j];
      }
    }
    }
  }
  if (const double az = abar[812]; az != 0.0) {
    abar[811] += az * v[784];
    abar[784] += az * v[811];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1092 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[1056 + j];
      }
    }
    }
  }
  if (const double az = abar[811]; az != 0.0) {
    abar[792] += az * v[803];
    abar[803] += az * v[792];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1076 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1084 + j];
      }
    }
    }
  }
  if (const double az = abar[810]; az != 0.0) {
    abar[805] += az * v[785];
    abar[785] += az * v[805];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1088 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1068 + j];
      }
    }
    }
  }
  if (const double az = abar[809]; az != 0.0) {
    abar[805] += az * v[788];
    abar[788] += az * v[805];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1088 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1072 + j];
      }
    }
    }
  }
  if (const double az = abar[808]; az != 0.0) {
    abar[805] += az * v[792];
    abar[792] += az * v[805];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1088 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1076 + j];
      }
    }
    }
  }
  if (const double az = abar[807]; az != 0.0) {
    abar[805] += az * v[797];
    abar[797] += az * v[805];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1088 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1080 + j];
      }
    }
    }
  }
  if (const double az = abar[806]; az != 0.0) {
    abar[805] += az * v[784];
    abar[784] += az * v[805];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1088 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[1056 + j];
      }
    }
    }
  }
  if (const double az = abar[805]; az != 0.0) {
    abar[797] += az * v[803];
    abar[803] += az * v[797];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1080 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1084 + j];
      }
    }
    }
  }
  if (const double az = abar[804]; az != 0.0) {
    abar[784] += az * v[803];
    abar[803] += az * v[784];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 11; ++i) {
        const double si = s * packed[1056 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1084 + j];
      }
    }
    }
  }
  if (const double az = abar[803]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kConstDiv, 783, -1, (0x1p+0)};
    const TapePartials d = tape_partials(n, v, 803);
    abar[783] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1052 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1052 + j];
      }
    }
    }
  }
  if (const double az = abar[802]; az != 0.0) {
    abar[666] += az;
    abar[759] -= az;
  }
  if (const double az = abar[801]; az != 0.0) {
    abar[287] += az;
    abar[760] -= az;
  }
  if (const double az = abar[800]; az != 0.0) {
    abar[260] += az;
    abar[761] -= az;
  }
  if (const double az = abar[799]; az != 0.0) {
    abar[243] += az;
    abar[762] -= az;
  }
  if (const double az = abar[798]; az != 0.0) {
    abar[362] += az;
    abar[763] -= az;
  }
  if (const double az = abar[797]; az != 0.0) {
    abar[361] += az;
    abar[764] -= az;
  }
  if (const double az = abar[796]; az != 0.0) {
    abar[667] += az;
    abar[766] -= az;
  }
  if (const double az = abar[795]; az != 0.0) {
    abar[259] += az;
    abar[767] -= az;
  }
  if (const double az = abar[794]; az != 0.0) {
    abar[245] += az;
    abar[768] -= az;
  }
  if (const double az = abar[793]; az != 0.0) {
    abar[360] += az;
    abar[769] -= az;
  }
  if (const double az = abar[792]; az != 0.0) {
    abar[359] += az;
    abar[770] -= az;
  }
  if (const double az = abar[791]; az != 0.0) {
    abar[668] += az;
    abar[772] -= az;
  }
  if (const double az = abar[790]; az != 0.0) {
    abar[722] += az;
    abar[773] -= az;
  }
  if (const double az = abar[789]; az != 0.0) {
    abar[725] += az;
    abar[774] -= az;
  }
  if (const double az = abar[788]; az != 0.0) {
    abar[705] += az;
    abar[775] -= az;
  }
  if (const double az = abar[787]; az != 0.0) {
    abar[665] += az;
    abar[777] -= az;
  }
  if (const double az = abar[786]; az != 0.0) {
    abar[737] += az;
    abar[778] -= az;
  }
  if (const double az = abar[785]; az != 0.0) {
    abar[700] += az;
    abar[779] -= az;
  }
  if (const double az = abar[784]; az != 0.0) {
    abar[664] += az;
    abar[781] -= az;
  }
  if (const double az = abar[783]; az != 0.0) {
    abar[754] += az;
    abar[782] -= az;
  }
  if (const double az = abar[782]; az != 0.0) {
    abar[780] += az * v[740];
    abar[740] += az * v[780];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1048 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1016 + j];
      }
    }
    }
  }
  if (const double az = abar[781]; az != 0.0) {
    abar[780] += az * v[672];
    abar[672] += az * v[780];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1048 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[980 + j];
      }
    }
    }
  }
  if (const double az = abar[780]; az != 0.0) {
    abar[740] += az * v[755];
    abar[755] += az * v[740];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1016 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1024 + j];
      }
    }
    }
  }
  if (const double az = abar[779]; az != 0.0) {
    abar[776] += az * v[740];
    abar[740] += az * v[776];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1044 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1016 + j];
      }
    }
    }
  }
  if (const double az = abar[778]; az != 0.0) {
    abar[776] += az * v[703];
    abar[703] += az * v[776];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1044 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1004 + j];
      }
    }
    }
  }
  if (const double az = abar[777]; az != 0.0) {
    abar[776] += az * v[672];
    abar[672] += az * v[776];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1044 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[980 + j];
      }
    }
    }
  }
  if (const double az = abar[776]; az != 0.0) {
    abar[703] += az * v[755];
    abar[755] += az * v[703];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1004 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1024 + j];
      }
    }
    }
  }
  if (const double az = abar[775]; az != 0.0) {
    abar[771] += az * v[740];
    abar[740] += az * v[771];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1040 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1016 + j];
      }
    }
    }
  }
  if (const double az = abar[774]; az != 0.0) {
    abar[771] += az * v[703];
    abar[703] += az * v[771];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1040 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1004 + j];
      }
    }
    }
  }
  if (const double az = abar[773]; az != 0.0) {
    abar[771] += az * v[721];
    abar[721] += az * v[771];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1040 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1008 + j];
      }
    }
    }
  }
  if (const double az = abar[772]; az != 0.0) {
    abar[771] += az * v[672];
    abar[672] += az * v[771];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1040 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[980 + j];
      }
    }
    }
  }
  if (const double az = abar[771]; az != 0.0) {
    abar[721] += az * v[755];
    abar[755] += az * v[721];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1008 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1024 + j];
      }
    }
    }
  }
  if (const double az = abar[770]; az != 0.0) {
    abar[765] += az * v[740];
    abar[740] += az * v[765];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1036 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1016 + j];
      }
    }
    }
  }
  if (const double az = abar[769]; az != 0.0) {
    abar[765] += az * v[703];
    abar[703] += az * v[765];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1036 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1004 + j];
      }
    }
    }
  }
  if (const double az = abar[768]; az != 0.0) {
    abar[765] += az * v[721];
    abar[721] += az * v[765];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1036 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1008 + j];
      }
    }
    }
  }
  if (const double az = abar[767]; az != 0.0) {
    abar[765] += az * v[363];
    abar[363] += az * v[765];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1036 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[484 + j];
      }
    }
    }
  }
  if (const double az = abar[766]; az != 0.0) {
    abar[765] += az * v[672];
    abar[672] += az * v[765];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1036 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[980 + j];
      }
    }
    }
  }
  if (const double az = abar[765]; az != 0.0) {
    abar[363] += az * v[755];
    abar[755] += az * v[363];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[484 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1024 + j];
      }
    }
    }
  }
  if (const double az = abar[764]; az != 0.0) {
    abar[758] += az * v[740];
    abar[740] += az * v[758];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1032 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1016 + j];
      }
    }
    }
  }
  if (const double az = abar[763]; az != 0.0) {
    abar[758] += az * v[703];
    abar[703] += az * v[758];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1032 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1004 + j];
      }
    }
    }
  }
  if (const double az = abar[762]; az != 0.0) {
    abar[758] += az * v[721];
    abar[721] += az * v[758];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1032 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1008 + j];
      }
    }
    }
  }
  if (const double az = abar[761]; az != 0.0) {
    abar[758] += az * v[363];
    abar[363] += az * v[758];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1032 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[484 + j];
      }
    }
    }
  }
  if (const double az = abar[760]; az != 0.0) {
    abar[758] += az * v[364];
    abar[364] += az * v[758];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1032 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[488 + j];
      }
    }
    }
  }
  if (const double az = abar[759]; az != 0.0) {
    abar[758] += az * v[672];
    abar[672] += az * v[758];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1032 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[980 + j];
      }
    }
    }
  }
  if (const double az = abar[758]; az != 0.0) {
    abar[364] += az * v[755];
    abar[755] += az * v[364];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[488 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1024 + j];
      }
    }
    }
  }
  if (const double az = abar[757]; az != 0.0) {
    abar[672] += az * v[755];
    abar[755] += az * v[672];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 11; ++i) {
        const double si = s * packed[980 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1024 + j];
      }
    }
    }
  }
  if (const double az = abar[756]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kConstDiv, 21, -1, (0x1p+0)};
    const TapePartials d = tape_partials(n, v, 756);
    abar[21] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 3; i < 4; ++i) {
        const double si = s * packed[56 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[56 + j];
      }
    }
    }
  }
  if (const double az = abar[755]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kConstDiv, 750, -1, (0x1p+0)};
    const TapePartials d = tape_partials(n, v, 755);
    abar[750] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[1020 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1020 + j];
      }
    }
    }
  }
  if (const double az = abar[754]; az != 0.0) {
    abar[389] += az;
    abar[753] += az;
  }
  if (const double az = abar[753]; az != 0.0) {
    abar[752] += az;
    abar[108] += az;
  }
  if (const double az = abar[752]; az != 0.0) {
    abar[751] += az;
    abar[109] += az;
  }
  if (const double az = abar[751]; az != 0.0) {
    abar[744] += az;
    abar[394] += az;
  }
  if (const double az = abar[750]; az != 0.0) {
    abar[388] += az;
    abar[749] += az;
  }
  if (const double az = abar[749]; az != 0.0) {
    abar[748] += az;
    abar[144] += az;
  }
  if (const double az = abar[748]; az != 0.0) {
    abar[747] += az;
    abar[145] += az;
  }
  if (const double az = abar[747]; az != 0.0) {
    abar[746] += az;
    abar[394] += az;
  }
  if (const double az = abar[746]; az != 0.0) {
    abar[745] += az;
  }
  if (const double az = abar[745]; az != 0.0) {
    abar[741] += az;
  }
  if (const double az = abar[744]; az != 0.0) {
    abar[743] += az;
  }
  if (const double az = abar[743]; az != 0.0) {
    abar[742] += az;
  }
  if (const double az = abar[742]; az != 0.0) {
    abar[728] += az;
    abar[730] -= az;
  }
  if (const double az = abar[741]; az != 0.0) {
    abar[728] += az;
    abar[730] += az;
  }
  if (const double az = abar[740]; az != 0.0) {
    abar[346] += az;
    abar[739] += az;
  }
  if (const double az = abar[739]; az != 0.0) {
    abar[738] += az;
    abar[143] += az;
  }
  if (const double az = abar[738]; az != 0.0) {
    abar[731] += az;
    abar[110] += az;
  }
  if (const double az = abar[737]; az != 0.0) {
    abar[390] += az;
    abar[736] += az;
  }
  if (const double az = abar[736]; az != 0.0) {
    abar[735] += az;
    abar[350] += az;
  }
  if (const double az = abar[735]; az != 0.0) {
    abar[734] += az;
    abar[351] += az;
  }
  if (const double az = abar[734]; az != 0.0) {
    abar[733] += az;
    abar[394] += az;
  }
  if (const double az = abar[733]; az != 0.0) {
    abar[732] += az;
  }
  if (const double az = abar[732]; az != 0.0) {
    abar[714] += az;
  }
  if (const double az = abar[731]; az != 0.0) {
    abar[729] += az;
  }
  if (const double az = abar[730]; az != 0.0) {
    abar[491] += az * v[727];
    abar[727] += az * v[491];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[740 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1012 + j];
      }
    }
    }
  }
  if (const double az = abar[729]; az != 0.0) {
    abar[499] += az * v[727];
    abar[727] += az * v[499];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[756 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1012 + j];
      }
    }
    }
  }
  if (const double az = abar[728]; az != 0.0) {
    abar[716] += az * (0x1p-1);
  }
  if (const double az = abar[727]; az != 0.0) {
    abar[726] += az * (0x1p-1);
  }
  if (const double az = abar[726]; az != 0.0) {
    abar[184] += az;
    abar[715] -= az;
  }
  if (const double az = abar[725]; az != 0.0) {
    abar[724] += az;
    abar[345] += az;
  }
  if (const double az = abar[724]; az != 0.0) {
    abar[723] += az;
    abar[112] += az;
  }
  if (const double az = abar[723]; az != 0.0) {
    abar[717] += az;
    abar[114] += az;
  }
  if (const double az = abar[722]; az != 0.0) {
    abar[718] += az;
    abar[206] += az;
  }
  if (const double az = abar[721]; az != 0.0) {
    abar[720] += az;
    abar[498] += az;
  }
  if (const double az = abar[720]; az != 0.0) {
    abar[719] += az;
    abar[115] += az;
  }
  if (const double az = abar[719]; az != 0.0) {
    abar[694] -= az;
  }
  if (const double az = abar[718]; az != 0.0) {
    abar[717] -= az;
  }
  if (const double az = abar[717]; az != 0.0) {
    abar[714] -= az;
  }
  if (const double az = abar[716]; az != 0.0) {
    abar[184] += az;
    abar[715] += az;
  }
  if (const double az = abar[715]; az != 0.0) {
    abar[710] += az;
    abar[81] += az;
  }
  if (const double az = abar[714]; az != 0.0) {
    abar[713] += az;
    abar[78] += az;
  }
  if (const double az = abar[713]; az != 0.0) {
    abar[712] += az;
    abar[79] += az;
  }
  if (const double az = abar[712]; az != 0.0) {
    abar[711] += az;
    abar[81] += az;
  }
  if (const double az = abar[711]; az != 0.0) {
    abar[707] += az;
  }
  if (const double az = abar[710]; az != 0.0) {
    abar[709] += az;
  }
  if (const double az = abar[709]; az != 0.0) {
    abar[708] += az;
  }
  if (const double az = abar[708]; az != 0.0) {
    abar[685] += az;
    abar[706] += az;
  }
  if (const double az = abar[707]; az != 0.0) {
    abar[685] += az;
    abar[706] -= az;
  }
  if (const double az = abar[706]; az != 0.0) {
    abar[687] += az;
    abar[512] -= az;
  }
  if (const double az = abar[705]; az != 0.0) {
    abar[704] += az;
    abar[349] += az;
  }
  if (const double az = abar[704]; az != 0.0) {
    abar[695] += az;
    abar[113] += az;
  }
  if (const double az = abar[703]; az != 0.0) {
    abar[347] += az;
    abar[702] += az;
  }
  if (const double az = abar[702]; az != 0.0) {
    abar[701] += az;
    abar[142] += az;
  }
  if (const double az = abar[701]; az != 0.0) {
    abar[696] += az;
    abar[353] += az;
  }
  if (const double az = abar[700]; az != 0.0) {
    abar[348] += az;
    abar[699] += az;
  }
  if (const double az = abar[699]; az != 0.0) {
    abar[698] += az;
    abar[107] += az;
  }
  if (const double az = abar[698]; az != 0.0) {
    abar[697] += az;
    abar[352] += az;
  }
  if (const double az = abar[697]; az != 0.0) {
    abar[690] += az;
  }
  if (const double az = abar[696]; az != 0.0) {
    abar[692] += az;
  }
  if (const double az = abar[695]; az != 0.0) {
    abar[23] += az * v[693];
    abar[693] += az * v[23];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[64 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1000 + j];
      }
    }
    }
  }
  if (const double az = abar[694]; az != 0.0) {
    abar[39] += az * v[693];
    abar[693] += az * v[39];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[100 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[1000 + j];
      }
    }
    }
  }
  if (const double az = abar[693]; az != 0.0) {
    abar[689] -= az;
  }
  if (const double az = abar[692]; az != 0.0) {
    abar[691] -= az;
  }
  if (const double az = abar[691]; az != 0.0) {
    abar[39] += az * v[689];
    abar[689] += az * v[39];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[100 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[996 + j];
      }
    }
    }
  }
  if (const double az = abar[690]; az != 0.0) {
    abar[23] += az * v[689];
    abar[689] += az * v[23];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[64 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[996 + j];
      }
    }
    }
  }
  if (const double az = abar[689]; az != 0.0) {
    abar[688] += az;
    abar[119] += az;
  }
  if (const double az = abar[688]; az != 0.0) {
    abar[686] += az;
    abar[511] += az;
  }
  if (const double az = abar[687]; az != 0.0) {
    abar[490] += az * v[684];
    abar[684] += az * v[490];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[736 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[992 + j];
      }
    }
    }
  }
  if (const double az = abar[686]; az != 0.0) {
    abar[487] += az * v[684];
    abar[684] += az * v[487];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[732 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[992 + j];
      }
    }
    }
  }
  if (const double az = abar[685]; az != 0.0) {
    abar[682] += az * (0x1p-1);
  }
  if (const double az = abar[684]; az != 0.0) {
    abar[683] += az * (0x1p-1);
  }
  if (const double az = abar[683]; az != 0.0) {
    abar[677] += az;
    abar[681] -= az;
  }
  if (const double az = abar[682]; az != 0.0) {
    abar[677] += az;
    abar[681] += az;
  }
  if (const double az = abar[681]; az != 0.0) {
    abar[680] += az;
    abar[51] += az;
  }
  if (const double az = abar[680]; az != 0.0) {
    abar[679] += az;
  }
  if (const double az = abar[679]; az != 0.0) {
    abar[678] += az;
  }
  if (const double az = abar[678]; az != 0.0) {
    abar[497] -= az;
  }
  if (const double az = abar[677]; az != 0.0) {
    abar[676] += az;
    abar[48] += az;
  }
  if (const double az = abar[676]; az != 0.0) {
    abar[675] += az;
    abar[49] += az;
  }
  if (const double az = abar[675]; az != 0.0) {
    abar[674] += az;
    abar[51] += az;
  }
  if (const double az = abar[674]; az != 0.0) {
    abar[673] += az;
  }
  if (const double az = abar[673]; az != 0.0) {
    abar[497] += az;
  }
  if (const double az = abar[672]; az != 0.0) {
    abar[634] += az;
    abar[671] -= az;
  }
  if (const double az = abar[671]; az != 0.0) {
    abar[670] += az;
    abar[626] += az;
  }
  if (const double az = abar[670]; az != 0.0) {
    abar[669] += az;
    abar[610] += az;
  }
  if (const double az = abar[669]; az != 0.0) {
    abar[131] += az;
    abar[653] += az;
  }
  if (const double az = abar[668]; az != 0.0) {
    abar[661] += az;
    abar[3] += az;
  }
  if (const double az = abar[667]; az != 0.0) {
    abar[662] += az;
    abar[2] += az;
  }
  if (const double az = abar[666]; az != 0.0) {
    abar[663] += az;
    abar[1] += az;
  }
  if (const double az = abar[665]; az != 0.0) {
    abar[656] += az;
    abar[635] -= az;
  }
  if (const double az = abar[664]; az != 0.0) {
    abar[657] += az;
    abar[647] -= az;
  }
  if (const double az = abar[663]; az != 0.0) {
    abar[658] += az;
    abar[601] -= az;
  }
  if (const double az = abar[662]; az != 0.0) {
    abar[659] += az;
    abar[612] -= az;
  }
  if (const double az = abar[661]; az != 0.0) {
    abar[660] += az;
    abar[600] -= az;
  }
  if (const double az = abar[660]; az != 0.0) {
    abar[648] += az * (0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[659]; az != 0.0) {
    abar[650] += az * (0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[658]; az != 0.0) {
    abar[652] += az * (0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[657]; az != 0.0) {
    abar[654] += az * (0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[656]; az != 0.0) {
    abar[655] += az * (0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[655]; az != 0.0) {
    abar[623] += az;
    abar[640] -= az;
  }
  if (const double az = abar[654]; az != 0.0) {
    abar[641] += az;
    abar[607] -= az;
  }
  if (const double az = abar[653]; az != 0.0) {
    abar[643] += az;
    abar[596] -= az;
  }
  if (const double az = abar[652]; az != 0.0) {
    abar[651] += az;
    abar[605] += az;
  }
  if (const double az = abar[651]; az != 0.0) {
    abar[637] += az;
    abar[620] += az;
  }
  if (const double az = abar[650]; az != 0.0) {
    abar[649] += az;
    abar[606] += az;
  }
  if (const double az = abar[649]; az != 0.0) {
    abar[638] += az;
    abar[621] += az;
  }
  if (const double az = abar[648]; az != 0.0) {
    abar[639] += az;
    abar[622] += az;
  }
  if (const double az = abar[647]; az != 0.0) {
    abar[646] += az;
    abar[609] += az;
  }
  if (const double az = abar[646]; az != 0.0) {
    abar[645] += az;
    abar[633] += az;
  }
  if (const double az = abar[645]; az != 0.0) {
    abar[88] += az;
    abar[644] += az;
  }
  if (const double az = abar[644]; az != 0.0) {
    abar[597] += az;
    abar[642] += az;
  }
  if (const double az = abar[643]; az != 0.0) {
    abar[23] += az * v[628];
    abar[628] += az * v[23];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[64 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[956 + j];
      }
    }
    }
  }
  if (const double az = abar[642]; az != 0.0) {
    abar[39] += az * v[628];
    abar[628] += az * v[39];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[100 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[956 + j];
      }
    }
    }
  }
  if (const double az = abar[641]; az != 0.0) {
    abar[292] += az * v[636];
    abar[636] += az * v[292];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 2; ++i) {
        const double si = s * packed[444 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[968 + j];
      }
    }
    }
  }
  if (const double az = abar[640]; az != 0.0) {
    abar[289] += az * v[636];
    abar[636] += az * v[289];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[440 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[968 + j];
      }
    }
    }
  }
  if (const double az = abar[639]; az != 0.0) {
    abar[100] += az * v[636];
    abar[636] += az * v[100];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[204 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[968 + j];
      }
    }
    }
  }
  if (const double az = abar[638]; az != 0.0) {
    abar[213] += az * v[636];
    abar[636] += az * v[213];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[356 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[968 + j];
      }
    }
    }
  }
  if (const double az = abar[637]; az != 0.0) {
    abar[214] += az * v[636];
    abar[636] += az * v[214];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[360 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[968 + j];
      }
    }
    }
  }
  if (const double az = abar[636]; az != 0.0) {
    abar[465] += az;
    abar[631] += az;
  }
  if (const double az = abar[635]; az != 0.0) {
    abar[629] += az;
    abar[632] += az;
  }
  if (const double az = abar[634]; az != 0.0) {
    abar[630] += az * (0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[633]; az != 0.0) {
    abar[631] += az * (0x1.3333333333333p-2);
  }
  if (const double az = abar[632]; az != 0.0) {
    abar[631] += az * (-0x1.0eb851eb851ecp+2);
  }
  if (const double az = abar[631]; az != 0.0) {
    abar[558] += az;
    abar[616] -= az;
  }
  if (const double az = abar[630]; az != 0.0) {
    abar[608] += az;
    abar[624] -= az;
  }
  if (const double az = abar[629]; az != 0.0) {
    abar[588] += az;
    abar[625] += az;
  }
  if (const double az = abar[628]; az != 0.0) {
    abar[613] += az;
    abar[627] += az;
  }
  if (const double az = abar[627]; az != 0.0) {
    abar[614] += az * (-0x1.3333333333333p-1);
  }
  if (const double az = abar[626]; az != 0.0) {
    abar[618] += az * (-0x1.3333333333333p-2);
  }
  if (const double az = abar[625]; az != 0.0) {
    abar[618] += az * (0x1.6b851eb851eb8p-1);
  }
  if (const double az = abar[624]; az != 0.0) {
    abar[292] += az * v[619];
    abar[619] += az * v[292];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 2; ++i) {
        const double si = s * packed[444 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[944 + j];
      }
    }
    }
  }
  if (const double az = abar[623]; az != 0.0) {
    abar[288] += az * v[619];
    abar[619] += az * v[288];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[436 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[944 + j];
      }
    }
    }
  }
  if (const double az = abar[622]; az != 0.0) {
    abar[97] += az * v[619];
    abar[619] += az * v[97];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[200 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[944 + j];
      }
    }
    }
  }
  if (const double az = abar[621]; az != 0.0) {
    abar[158] += az * v[619];
    abar[619] += az * v[158];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[264 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[944 + j];
      }
    }
    }
  }
  if (const double az = abar[620]; az != 0.0) {
    abar[153] += az * v[619];
    abar[619] += az * v[153];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[260 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[944 + j];
      }
    }
    }
  }
  if (const double az = abar[619]; az != 0.0) {
    abar[463] += az;
    abar[618] += az;
  }
  if (const double az = abar[618]; az != 0.0) {
    abar[617] += az;
    abar[557] += az;
  }
  if (const double az = abar[617]; az != 0.0) {
    abar[23] += az * v[615];
    abar[615] += az * v[23];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[64 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[932 + j];
      }
    }
    }
  }
  if (const double az = abar[616]; az != 0.0) {
    abar[39] += az * v[615];
    abar[615] += az * v[39];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[100 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[932 + j];
      }
    }
    }
  }
  if (const double az = abar[615]; az != 0.0) {
    abar[495] += az;
    abar[614] += az;
  }
  if (const double az = abar[614]; az != 0.0) {
    abar[595] += az;
    abar[598] -= az;
  }
  if (const double az = abar[613]; az != 0.0) {
    abar[505] += az;
    abar[612] += az;
  }
  if (const double az = abar[612]; az != 0.0) {
    abar[585] += az;
    abar[611] += az;
  }
  if (const double az = abar[611]; az != 0.0) {
    abar[582] += az * (0x1.c7ae147ae147bp+2);
  }
  if (const double az = abar[610]; az != 0.0) {
    abar[603] += az * (0x1.0eb851eb851ecp+2);
  }
  if (const double az = abar[609]; az != 0.0) {
    abar[603] += az * (-0x1.6b851eb851eb8p-1);
  }
  if (const double az = abar[608]; az != 0.0) {
    abar[289] += az * v[604];
    abar[604] += az * v[289];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[440 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[920 + j];
      }
    }
    }
  }
  if (const double az = abar[607]; az != 0.0) {
    abar[288] += az * v[604];
    abar[604] += az * v[288];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[436 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[920 + j];
      }
    }
    }
  }
  if (const double az = abar[606]; az != 0.0) {
    abar[179] += az * v[604];
    abar[604] += az * v[179];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 2; ++i) {
        const double si = s * packed[288 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[920 + j];
      }
    }
    }
  }
  if (const double az = abar[605]; az != 0.0) {
    abar[180] += az * v[604];
    abar[604] += az * v[180];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 2; ++i) {
        const double si = s * packed[292 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[920 + j];
      }
    }
    }
  }
  if (const double az = abar[604]; az != 0.0) {
    abar[464] += az;
    abar[603] += az;
  }
  if (const double az = abar[603]; az != 0.0) {
    abar[462] += az;
    abar[602] += az;
  }
  if (const double az = abar[602]; az != 0.0) {
    abar[599] += az;
    abar[594] += az;
  }
  if (const double az = abar[601]; az != 0.0) {
    abar[584] -= az;
  }
  if (const double az = abar[600]; az != 0.0) {
    abar[587] -= az;
  }
  if (const double az = abar[599]; az != 0.0) {
    abar[24] += az * v[583];
    abar[583] += az * v[24];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[68 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[884 + j];
      }
    }
    }
  }
  if (const double az = abar[598]; az != 0.0) {
    abar[19] += az * v[583];
    abar[583] += az * v[19];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[52 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[884 + j];
      }
    }
    }
  }
  if (const double az = abar[597]; az != 0.0) {
    abar[23] += az * v[592];
    abar[592] += az * v[23];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[64 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[896 + j];
      }
    }
    }
  }
  if (const double az = abar[596]; az != 0.0) {
    abar[39] += az * v[592];
    abar[592] += az * v[39];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[100 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[896 + j];
      }
    }
    }
  }
  if (const double az = abar[595]; az != 0.0) {
    abar[24] += az * v[593];
    abar[593] += az * v[24];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[68 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[908 + j];
      }
    }
    }
  }
  if (const double az = abar[594]; az != 0.0) {
    abar[19] += az * v[593];
    abar[593] += az * v[19];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[52 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[908 + j];
      }
    }
    }
  }
  if (const double az = abar[593]; az != 0.0) {
    abar[508] += az;
    abar[589] += az;
  }
  if (const double az = abar[592]; az != 0.0) {
    abar[591] += az;
    abar[577] += az;
  }
  if (const double az = abar[591]; az != 0.0) {
    abar[472] += az;
    abar[590] += az;
  }
  if (const double az = abar[590]; az != 0.0) {
    abar[573] += az;
    abar[570] -= az;
  }
  if (const double az = abar[589]; az != 0.0) {
    abar[579] += az;
    abar[580] -= az;
  }
  if (const double az = abar[588]; az != 0.0) {
    abar[132] += az;
    abar[587] += az;
  }
  if (const double az = abar[587]; az != 0.0) {
    abar[263] += az;
    abar[586] += az;
  }
  if (const double az = abar[586]; az != 0.0) {
    abar[571] += az;
    abar[572] += az;
  }
  if (const double az = abar[585]; az != 0.0) {
    abar[553] += az;
    abar[584] += az;
  }
  if (const double az = abar[584]; az != 0.0) {
    abar[407] += az;
    abar[575] += az;
  }
  if (const double az = abar[583]; az != 0.0) {
    abar[545] += az;
    abar[582] += az;
  }
  if (const double az = abar[582]; az != 0.0) {
    abar[581] += az;
    abar[578] += az;
  }
  if (const double az = abar[581]; az != 0.0) {
    abar[25] += az * v[574];
    abar[574] += az * v[25];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[72 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[860 + j];
      }
    }
    }
  }
  if (const double az = abar[580]; az != 0.0) {
    abar[38] += az * v[574];
    abar[574] += az * v[38];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[96 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[860 + j];
      }
    }
    }
  }
  if (const double az = abar[579]; az != 0.0) {
    abar[25] += az * v[576];
    abar[576] += az * v[25];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[72 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[872 + j];
      }
    }
    }
  }
  if (const double az = abar[578]; az != 0.0) {
    abar[38] += az * v[576];
    abar[576] += az * v[38];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[96 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[872 + j];
      }
    }
    }
  }
  if (const double az = abar[577]; az != 0.0) {
    abar[551] += az * (0x1.3333333333333p-1);
  }
  if (const double az = abar[576]; az != 0.0) {
    abar[556] += az * (0x1.518p+11);
  }
  if (const double az = abar[575]; az != 0.0) {
    abar[574] += az * (0x1.16a9264e209ddp+3);
  }
  if (const double az = abar[574]; az != 0.0) {
    abar[565] += az * (0x1.518p+11);
  }
  if (const double az = abar[573]; az != 0.0) {
    abar[24] += az * v[566];
    abar[566] += az * v[24];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[68 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[836 + j];
      }
    }
    }
  }
  if (const double az = abar[572]; az != 0.0) {
    abar[19] += az * v[566];
    abar[566] += az * v[19];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[52 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[836 + j];
      }
    }
    }
  }
  if (const double az = abar[571]; az != 0.0) {
    abar[24] += az * v[569];
    abar[569] += az * v[24];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[68 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[848 + j];
      }
    }
    }
  }
  if (const double az = abar[570]; az != 0.0) {
    abar[19] += az * v[569];
    abar[569] += az * v[19];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[52 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[848 + j];
      }
    }
    }
  }
  if (const double az = abar[569]; az != 0.0) {
    abar[568] += az;
    abar[548] += az;
  }
  if (const double az = abar[568]; az != 0.0) {
    abar[528] += az;
    abar[567] += az;
  }
  if (const double az = abar[567]; az != 0.0) {
    abar[560] += az;
    abar[530] += az;
  }
  if (const double az = abar[566]; az != 0.0) {
    abar[357] += az;
    abar[561] += az;
  }
  if (const double az = abar[565]; az != 0.0) {
    abar[564] += az;
    abar[168] += az;
  }
  if (const double az = abar[564]; az != 0.0) {
    abar[482] += az;
    abar[563] += az;
  }
  if (const double az = abar[563]; az != 0.0) {
    abar[562] += az;
    abar[476] -= az;
  }
  if (const double az = abar[562]; az != 0.0) {
    abar[544] += az;
    abar[506] -= az;
  }
  if (const double az = abar[561]; az != 0.0) {
    abar[531] += az;
    abar[559] -= az;
  }
  if (const double az = abar[560]; az != 0.0) {
    abar[25] += az * v[550];
    abar[550] += az * v[25];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[72 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[812 + j];
      }
    }
    }
  }
  if (const double az = abar[559]; az != 0.0) {
    abar[38] += az * v[550];
    abar[550] += az * v[38];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[96 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[812 + j];
      }
    }
    }
  }
  if (const double az = abar[558]; az != 0.0) {
    abar[23] += az * v[552];
    abar[552] += az * v[23];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[64 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[824 + j];
      }
    }
    }
  }
  if (const double az = abar[557]; az != 0.0) {
    abar[39] += az * v[552];
    abar[552] += az * v[39];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[100 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[824 + j];
      }
    }
    }
  }
  if (const double az = abar[556]; az != 0.0) {
    abar[481] += az;
    abar[555] += az;
  }
  if (const double az = abar[555]; az != 0.0) {
    abar[554] += az;
    abar[479] += az;
  }
  if (const double az = abar[554]; az != 0.0) {
    abar[507] += az;
    abar[543] += az;
  }
  if (const double az = abar[553]; az != 0.0) {
    abar[365] += az;
    abar[546] += az;
  }
  if (const double az = abar[552]; az != 0.0) {
    abar[460] += az;
    abar[551] += az;
  }
  if (const double az = abar[551]; az != 0.0) {
    abar[526] += az;
    abar[547] += az;
  }
  if (const double az = abar[550]; az != 0.0) {
    abar[537] += az;
    abar[549] += az;
  }
  if (const double az = abar[549]; az != 0.0) {
    abar[547] += az * (-0x1.16a9264e209ddp+3);
  }
  if (const double az = abar[548]; az != 0.0) {
    abar[547] += az * (-0x1.c7ae147ae147bp+2);
  }
  if (const double az = abar[547]; az != 0.0) {
    abar[536] += az * (0x1.518p+11);
  }
  if (const double az = abar[546]; az != 0.0) {
    abar[545] += az * (0x1.c7ae147ae147bp+1);
  }
  if (const double az = abar[545]; az != 0.0) {
    abar[542] += az * (0x1.9p+7);
  }
  if (const double az = abar[544]; az != 0.0) {
    abar[25] += az * v[540];
    abar[540] += az * v[25];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[72 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[800 + j];
      }
    }
    }
  }
  if (const double az = abar[543]; az != 0.0) {
    abar[38] += az * v[540];
    abar[540] += az * v[38];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[96 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[800 + j];
      }
    }
    }
  }
  if (const double az = abar[542]; az != 0.0) {
    abar[541] += az;
    abar[171] += az;
  }
  if (const double az = abar[541]; az != 0.0) {
    abar[469] += az;
    abar[539] += az;
  }
  if (const double az = abar[540]; az != 0.0) {
    abar[539] += az;
    abar[169] += az;
  }
  if (const double az = abar[539]; az != 0.0) {
    abar[538] += az;
    abar[454] -= az;
  }
  if (const double az = abar[538]; az != 0.0) {
    abar[501] -= az;
  }
  if (const double az = abar[537]; az != 0.0) {
    abar[384] += az;
    abar[534] += az;
  }
  if (const double az = abar[536]; az != 0.0) {
    abar[520] += az;
    abar[535] += az;
  }
  if (const double az = abar[535]; az != 0.0) {
    abar[533] += az * (-0x1.16a9264e209ddp+3);
  }
  if (const double az = abar[534]; az != 0.0) {
    abar[533] += az * (0x1.4a5d2de3ef5p+13);
  }
  if (const double az = abar[533]; az != 0.0) {
    abar[532] += az;
    abar[282] -= az;
  }
  if (const double az = abar[532]; az != 0.0) {
    abar[522] += az;
    abar[283] -= az;
  }
  if (const double az = abar[531]; az != 0.0) {
    abar[25] += az * v[529];
    abar[529] += az * v[25];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[72 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[788 + j];
      }
    }
    }
  }
  if (const double az = abar[530]; az != 0.0) {
    abar[38] += az * v[529];
    abar[529] += az * v[38];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[96 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[788 + j];
      }
    }
    }
  }
  if (const double az = abar[529]; az != 0.0) {
    abar[382] += az;
    abar[525] += az;
  }
  if (const double az = abar[528]; az != 0.0) {
    abar[518] += az;
    abar[527] += az;
  }
  if (const double az = abar[527]; az != 0.0) {
    abar[526] += az * (-0x1.c7ae147ae147bp+1);
  }
  if (const double az = abar[526]; az != 0.0) {
    abar[517] += az * (0x1.9p+7);
  }
  if (const double az = abar[525]; az != 0.0) {
    abar[524] += az * (0x1.f48p+11);
  }
  if (const double az = abar[524]; az != 0.0) {
    abar[523] += az;
    abar[381] += az;
  }
  if (const double az = abar[523]; az != 0.0) {
    abar[284] += az;
    abar[521] += az;
  }
  if (const double az = abar[522]; az != 0.0) {
    abar[25] += az * v[513];
    abar[513] += az * v[25];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[72 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[776 + j];
      }
    }
    }
  }
  if (const double az = abar[521]; az != 0.0) {
    abar[38] += az * v[513];
    abar[513] += az * v[38];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[96 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[776 + j];
      }
    }
    }
  }
  if (const double az = abar[520]; az != 0.0) {
    abar[480] += az;
    abar[519] += az;
  }
  if (const double az = abar[519]; az != 0.0) {
    abar[448] += az;
    abar[514] += az;
  }
  if (const double az = abar[518]; az != 0.0) {
    abar[261] += az;
    abar[515] += az;
  }
  if (const double az = abar[517]; az != 0.0) {
    abar[470] += az;
    abar[516] += az;
  }
  if (const double az = abar[516]; az != 0.0) {
    abar[513] += az * (-0x1.c7ae147ae147bp+1);
  }
  if (const double az = abar[515]; az != 0.0) {
    abar[513] += az * (0x1.a7740da740da7p+9);
  }
  if (const double az = abar[514]; az != 0.0) {
    abar[513] += az * (-0x1.c7ae147ae147bp+2);
  }
  if (const double az = abar[513]; az != 0.0) {
    abar[485] += az;
    abar[199] -= az;
  }
  if (const double az = abar[512]; az != 0.0) {
    abar[487] += az * v[510];
    abar[510] += az * v[487];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[732 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[772 + j];
      }
    }
    }
  }
  if (const double az = abar[511]; az != 0.0) {
    abar[490] += az * v[510];
    abar[510] += az * v[490];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[736 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[772 + j];
      }
    }
    }
  }
  if (const double az = abar[510]; az != 0.0) {
    abar[509] += az;
    abar[44] += az;
  }
  if (const double az = abar[509]; az != 0.0) {
    abar[500] += az * (-0x1.9cb8d0369d039p+16);
  }
  if (const double az = abar[508]; az != 0.0) {
    abar[504] += az * (0x1.9p+7);
  }
  if (const double az = abar[507]; az != 0.0) {
    abar[25] += az * v[503];
    abar[503] += az * v[25];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[72 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[760 + j];
      }
    }
    }
  }
  if (const double az = abar[506]; az != 0.0) {
    abar[38] += az * v[503];
    abar[503] += az * v[38];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[96 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[760 + j];
      }
    }
    }
  }
  if (const double az = abar[505]; az != 0.0) {
    abar[279] += az;
    abar[496] += az;
  }
  if (const double az = abar[504]; az != 0.0) {
    abar[468] += az;
    abar[503] += az;
  }
  if (const double az = abar[503]; az != 0.0) {
    abar[502] += az;
    abar[459] += az;
  }
  if (const double az = abar[502]; az != 0.0) {
    abar[24] += az * v[492];
    abar[492] += az * v[24];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[68 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[744 + j];
      }
    }
    }
  }
  if (const double az = abar[501]; az != 0.0) {
    abar[19] += az * v[492];
    abar[492] += az * v[19];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[52 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[744 + j];
      }
    }
    }
  }
  if (const double az = abar[500]; az != 0.0) {
    abar[486] -= az;
  }
  if (const double az = abar[499]; az != 0.0) {
    abar[488] -= az;
  }
  if (const double az = abar[498]; az != 0.0) {
    abar[484] += az * (-0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[497]; az != 0.0) {
    abar[489] += az * (-0x1.9cb8d0369d039p+16);
  }
  if (const double az = abar[496]; az != 0.0) {
    abar[495] += az * (-0x1.3333333333333p-2);
  }
  if (const double az = abar[495]; az != 0.0) {
    abar[494] += az * (0x1.2e66666666666p+4);
  }
  if (const double az = abar[494]; az != 0.0) {
    abar[493] += az;
    abar[174] += az;
  }
  if (const double az = abar[493]; az != 0.0) {
    abar[443] += az;
    abar[483] += az;
  }
  if (const double az = abar[492]; az != 0.0) {
    abar[483] += az;
    abar[172] += az;
  }
  if (const double az = abar[491]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kCos, 52, -1, (0x0p+0)};
    const TapePartials d = tape_partials(n, v, 491);
    abar[52] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[120 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[120 + j];
      }
    }
    }
  }
  if (const double az = abar[490]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kCos, 53, -1, (0x0p+0)};
    const TapePartials d = tape_partials(n, v, 490);
    abar[53] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[124 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[124 + j];
      }
    }
    }
  }
  if (const double az = abar[489]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kCos, 54, -1, (0x0p+0)};
    const TapePartials d = tape_partials(n, v, 489);
    abar[54] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[128 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[128 + j];
      }
    }
    }
  }
  if (const double az = abar[488]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kSin, 52, -1, (0x0p+0)};
    const TapePartials d = tape_partials(n, v, 488);
    abar[52] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[120 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[120 + j];
      }
    }
    }
  }
  if (const double az = abar[487]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kSin, 53, -1, (0x0p+0)};
    const TapePartials d = tape_partials(n, v, 487);
    abar[53] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[124 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[124 + j];
      }
    }
    }
  }
  if (const double az = abar[486]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kSin, 54, -1, (0x0p+0)};
    const TapePartials d = tape_partials(n, v, 486);
    abar[54] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[128 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[128 + j];
      }
    }
    }
  }
  if (const double az = abar[485]; az != 0.0) {
    abar[223] -= az;
  }
  if (const double az = abar[484]; az != 0.0) {
    abar[298] -= az;
  }
  if (const double az = abar[483]; az != 0.0) {
    abar[434] -= az;
  }
  if (const double az = abar[482]; az != 0.0) {
    abar[474] += az;
    abar[432] -= az;
  }
  if (const double az = abar[481]; az != 0.0) {
    abar[433] += az;
    abar[477] -= az;
  }
  if (const double az = abar[480]; az != 0.0) {
    abar[478] += az;
    abar[475] -= az;
  }
  if (const double az = abar[479]; az != 0.0) {
    abar[466] += az * v[41];
    abar[41] += az * v[466];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 11; ++i) {
        const double si = s * packed[696 + i];
        for (int j = 8; j < 12; ++j) half[i * 16 + j] += si * packed[100 + j];
      }
    }
    }
  }
  if (const double az = abar[478]; az != 0.0) {
    abar[278] += az * v[471];
    abar[471] += az * v[278];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[424 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[708 + j];
      }
    }
    }
  }
  if (const double az = abar[477]; az != 0.0) {
    abar[264] += az * v[471];
    abar[471] += az * v[264];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 11; ++i) {
        const double si = s * packed[364 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[708 + j];
      }
    }
    }
  }
  if (const double az = abar[476]; az != 0.0) {
    abar[473] += az * v[41];
    abar[41] += az * v[473];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 11; ++i) {
        const double si = s * packed[720 + i];
        for (int j = 8; j < 12; ++j) half[i * 16 + j] += si * packed[100 + j];
      }
    }
    }
  }
  if (const double az = abar[475]; az != 0.0) {
    abar[336] += az * v[473];
    abar[473] += az * v[336];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[448 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[720 + j];
      }
    }
    }
  }
  if (const double az = abar[474]; az != 0.0) {
    abar[264] += az * v[473];
    abar[473] += az * v[264];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 11; ++i) {
        const double si = s * packed[364 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[720 + j];
      }
    }
    }
  }
  if (const double az = abar[473]; az != 0.0) {
    abar[451] += az;
    abar[457] += az;
  }
  if (const double az = abar[472]; az != 0.0) {
    abar[280] += az;
    abar[461] += az;
  }
  if (const double az = abar[471]; az != 0.0) {
    abar[466] += az;
    abar[276] += az;
  }
  if (const double az = abar[470]; az != 0.0) {
    abar[467] += az;
    abar[448] += az;
  }
  if (const double az = abar[469]; az != 0.0) {
    abar[452] += az;
    abar[430] -= az;
  }
  if (const double az = abar[468]; az != 0.0) {
    abar[431] += az;
    abar[455] -= az;
  }
  if (const double az = abar[467]; az != 0.0) {
    abar[456] += az;
    abar[453] -= az;
  }
  if (const double az = abar[466]; az != 0.0) {
    abar[458] += az;
    abar[450] -= az;
  }
  if (const double az = abar[465]; az != 0.0) {
    abar[417] += az * (0x1.9785p+16);
  }
  if (const double az = abar[464]; az != 0.0) {
    abar[418] += az * (0x1.9785p+16);
  }
  if (const double az = abar[463]; az != 0.0) {
    abar[419] += az * (0x1.9785p+16);
  }
  if (const double az = abar[462]; az != 0.0) {
    abar[442] += az * (0x1.2e66666666666p+4);
  }
  if (const double az = abar[461]; az != 0.0) {
    abar[460] += az * (0x1.3333333333333p-2);
  }
  if (const double az = abar[460]; az != 0.0) {
    abar[445] += az * (0x1.2e66666666666p+4);
  }
  if (const double az = abar[459]; az != 0.0) {
    abar[440] += az * v[5];
    abar[5] += az * v[440];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 11; ++i) {
        const double si = s * packed[648 + i];
        for (int j = 8; j < 12; ++j) half[i * 16 + j] += si * packed[-4 + j];
      }
    }
    }
  }
  if (const double az = abar[458]; az != 0.0) {
    abar[25] += az * v[446];
    abar[446] += az * v[25];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[72 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[660 + j];
      }
    }
    }
  }
  if (const double az = abar[457]; az != 0.0) {
    abar[38] += az * v[446];
    abar[446] += az * v[38];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[96 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[660 + j];
      }
    }
    }
  }
  if (const double az = abar[456]; az != 0.0) {
    abar[175] += az * v[447];
    abar[447] += az * v[175];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[268 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[672 + j];
      }
    }
    }
  }
  if (const double az = abar[455]; az != 0.0) {
    abar[183] += az * v[447];
    abar[447] += az * v[183];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 10; ++i) {
        const double si = s * packed[304 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[672 + j];
      }
    }
    }
  }
  if (const double az = abar[454]; az != 0.0) {
    abar[449] += az * v[5];
    abar[5] += az * v[449];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 11; ++i) {
        const double si = s * packed[684 + i];
        for (int j = 8; j < 12; ++j) half[i * 16 + j] += si * packed[-4 + j];
      }
    }
    }
  }
  if (const double az = abar[453]; az != 0.0) {
    abar[266] += az * v[449];
    abar[449] += az * v[266];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[376 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[684 + j];
      }
    }
    }
  }
  if (const double az = abar[452]; az != 0.0) {
    abar[183] += az * v[449];
    abar[449] += az * v[183];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 10; ++i) {
        const double si = s * packed[304 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[684 + j];
      }
    }
    }
  }
  if (const double az = abar[451]; az != 0.0) {
    abar[25] += az * v[449];
    abar[449] += az * v[25];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[72 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[684 + j];
      }
    }
    }
  }
  if (const double az = abar[450]; az != 0.0) {
    abar[38] += az * v[449];
    abar[449] += az * v[38];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[96 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[684 + j];
      }
    }
    }
  }
  if (const double az = abar[449]; az != 0.0) {
    abar[438] += az;
    abar[410] += az;
  }
  if (const double az = abar[448]; az != 0.0) {
    abar[439] += az;
    abar[250] += az;
  }
  if (const double az = abar[447]; az != 0.0) {
    abar[440] += az;
    abar[202] += az;
  }
  if (const double az = abar[446]; az != 0.0) {
    abar[440] += az;
    abar[200] += az;
  }
  if (const double az = abar[445]; az != 0.0) {
    abar[444] += az;
    abar[252] += az;
  }
  if (const double az = abar[444]; az != 0.0) {
    abar[441] += az;
    abar[439] += az;
  }
  if (const double az = abar[443]; az != 0.0) {
    abar[429] += az;
    abar[412] -= az;
  }
  if (const double az = abar[442]; az != 0.0) {
    abar[435] += az;
    abar[428] -= az;
  }
  if (const double az = abar[441]; az != 0.0) {
    abar[413] += az;
    abar[436] -= az;
  }
  if (const double az = abar[440]; az != 0.0) {
    abar[411] += az;
    abar[437] -= az;
  }
  if (const double az = abar[439]; az != 0.0) {
    abar[416] += az * v[40];
    abar[40] += az * v[416];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 11; ++i) {
        const double si = s * packed[564 + i];
        for (int j = 4; j < 8; ++j) half[i * 16 + j] += si * packed[100 + j];
      }
    }
    }
  }
  if (const double az = abar[438]; az != 0.0) {
    abar[24] += az * v[420];
    abar[420] += az * v[24];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[68 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[576 + j];
      }
    }
    }
  }
  if (const double az = abar[437]; az != 0.0) {
    abar[19] += az * v[420];
    abar[420] += az * v[19];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[52 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[576 + j];
      }
    }
    }
  }
  if (const double az = abar[436]; az != 0.0) {
    abar[89] += az * v[421];
    abar[421] += az * v[89];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 9; ++i) {
        const double si = s * packed[176 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[588 + j];
      }
    }
    }
  }
  if (const double az = abar[435]; az != 0.0) {
    abar[182] += az * v[421];
    abar[421] += az * v[182];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 7; ++i) {
        const double si = s * packed[296 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[588 + j];
      }
    }
    }
  }
  if (const double az = abar[434]; az != 0.0) {
    abar[422] += az * v[40];
    abar[40] += az * v[422];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 11; ++i) {
        const double si = s * packed[600 + i];
        for (int j = 4; j < 8; ++j) half[i * 16 + j] += si * packed[100 + j];
      }
    }
    }
  }
  if (const double az = abar[433]; az != 0.0) {
    abar[336] += az * v[425];
    abar[425] += az * v[336];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[448 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[612 + j];
      }
    }
    }
  }
  if (const double az = abar[432]; az != 0.0) {
    abar[278] += az * v[425];
    abar[425] += az * v[278];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[424 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[612 + j];
      }
    }
    }
  }
  if (const double az = abar[431]; az != 0.0) {
    abar[266] += az * v[426];
    abar[426] += az * v[266];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[376 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[624 + j];
      }
    }
    }
  }
  if (const double az = abar[430]; az != 0.0) {
    abar[175] += az * v[426];
    abar[426] += az * v[175];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[268 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[624 + j];
      }
    }
    }
  }
  if (const double az = abar[429]; az != 0.0) {
    abar[89] += az * v[427];
    abar[427] += az * v[89];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 9; ++i) {
        const double si = s * packed[176 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[636 + j];
      }
    }
    }
  }
  if (const double az = abar[428]; az != 0.0) {
    abar[135] += az * v[427];
    abar[427] += az * v[135];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 7; ++i) {
        const double si = s * packed[244 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[636 + j];
      }
    }
    }
  }
  if (const double az = abar[427]; az != 0.0) {
    abar[422] += az;
    abar[139] += az;
  }
  if (const double az = abar[426]; az != 0.0) {
    abar[423] += az;
    abar[274] += az;
  }
  if (const double az = abar[425]; az != 0.0) {
    abar[424] += az;
    abar[338] += az;
  }
  if (const double az = abar[424]; az != 0.0) {
    abar[423] += az;
    abar[272] += az;
  }
  if (const double az = abar[423]; az != 0.0) {
    abar[422] += az;
    abar[137] += az;
  }
  if (const double az = abar[422]; az != 0.0) {
    abar[415] += az;
    abar[408] += az;
  }
  if (const double az = abar[421]; az != 0.0) {
    abar[416] += az;
    abar[205] += az;
  }
  if (const double az = abar[420]; az != 0.0) {
    abar[416] += az;
    abar[203] += az;
  }
  if (const double az = abar[419]; az != 0.0) {
    abar[396] += az;
    abar[397] -= az;
  }
  if (const double az = abar[418]; az != 0.0) {
    abar[399] += az;
    abar[395] -= az;
  }
  if (const double az = abar[417]; az != 0.0) {
    abar[398] += az;
    abar[400] -= az;
  }
  if (const double az = abar[416]; az != 0.0) {
    abar[409] += az;
    abar[414] -= az;
  }
  if (const double az = abar[415]; az != 0.0) {
    abar[23] += az * v[402];
    abar[402] += az * v[23];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[64 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[528 + j];
      }
    }
    }
  }
  if (const double az = abar[414]; az != 0.0) {
    abar[39] += az * v[402];
    abar[402] += az * v[39];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[100 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[528 + j];
      }
    }
    }
  }
  if (const double az = abar[413]; az != 0.0) {
    abar[135] += az * v[404];
    abar[404] += az * v[135];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 7; ++i) {
        const double si = s * packed[244 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[540 + j];
      }
    }
    }
  }
  if (const double az = abar[412]; az != 0.0) {
    abar[182] += az * v[404];
    abar[404] += az * v[182];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 7; ++i) {
        const double si = s * packed[296 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[540 + j];
      }
    }
    }
  }
  if (const double az = abar[411]; az != 0.0) {
    abar[24] += az * v[404];
    abar[404] += az * v[24];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[68 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[540 + j];
      }
    }
    }
  }
  if (const double az = abar[410]; az != 0.0) {
    abar[19] += az * v[404];
    abar[404] += az * v[19];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[52 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[540 + j];
      }
    }
    }
  }
  if (const double az = abar[409]; az != 0.0) {
    abar[23] += az * v[406];
    abar[406] += az * v[23];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[64 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[552 + j];
      }
    }
    }
  }
  if (const double az = abar[408]; az != 0.0) {
    abar[39] += az * v[406];
    abar[406] += az * v[39];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[100 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[552 + j];
      }
    }
    }
  }
  if (const double az = abar[407]; az != 0.0) {
    abar[383] += az;
    abar[167] += az;
  }
  if (const double az = abar[406]; az != 0.0) {
    abar[405] += az;
    abar[75] += az;
  }
  if (const double az = abar[405]; az != 0.0) {
    abar[391] += az;
    abar[73] += az;
  }
  if (const double az = abar[404]; az != 0.0) {
    abar[403] += az;
    abar[72] += az;
  }
  if (const double az = abar[403]; az != 0.0) {
    abar[392] += az;
    abar[116] += az;
  }
  if (const double az = abar[402]; az != 0.0) {
    abar[401] += az;
    abar[117] += az;
  }
  if (const double az = abar[401]; az != 0.0) {
    abar[393] += az;
    abar[76] += az;
  }
  if (const double az = abar[400]; az != 0.0) {
    abar[70] += az * v[391];
    abar[391] += az * v[70];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 9; ++i) {
        const double si = s * packed[136 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[492 + j];
      }
    }
    }
  }
  if (const double az = abar[399]; az != 0.0) {
    abar[71] += az * v[391];
    abar[391] += az * v[71];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 7; ++i) {
        const double si = s * packed[148 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[492 + j];
      }
    }
    }
  }
  if (const double az = abar[398]; az != 0.0) {
    abar[91] += az * v[392];
    abar[392] += az * v[91];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 7; ++i) {
        const double si = s * packed[192 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[504 + j];
      }
    }
    }
  }
  if (const double az = abar[397]; az != 0.0) {
    abar[71] += az * v[392];
    abar[392] += az * v[71];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 7; ++i) {
        const double si = s * packed[148 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[504 + j];
      }
    }
    }
  }
  if (const double az = abar[396]; az != 0.0) {
    abar[70] += az * v[393];
    abar[393] += az * v[70];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 9; ++i) {
        const double si = s * packed[136 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[516 + j];
      }
    }
    }
  }
  if (const double az = abar[395]; az != 0.0) {
    abar[91] += az * v[393];
    abar[393] += az * v[91];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 7; ++i) {
        const double si = s * packed[192 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[516 + j];
      }
    }
    }
  }
  if (const double az = abar[394]; az != 0.0) {
    abar[358] += az * (0x1p+1);
  }
  if (const double az = abar[393]; az != 0.0) {
    abar[368] += az * (-0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[392]; az != 0.0) {
    abar[370] += az * (-0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[391]; az != 0.0) {
    abar[373] += az * (-0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[390]; az != 0.0) {
    abar[385] += az * (0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[389]; az != 0.0) {
    abar[386] += az * (0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[388]; az != 0.0) {
    abar[387] += az * (0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[387]; az != 0.0) {
    abar[320] += az;
    abar[375] -= az;
  }
  if (const double az = abar[386]; az != 0.0) {
    abar[310] += az;
    abar[375] -= az;
  }
  if (const double az = abar[385]; az != 0.0) {
    abar[299] += az;
    abar[375] -= az;
  }
  if (const double az = abar[384]; az != 0.0) {
    abar[376] += az;
    abar[281] -= az;
  }
  if (const double az = abar[383]; az != 0.0) {
    abar[379] += az;
    abar[377] -= az;
  }
  if (const double az = abar[382]; az != 0.0) {
    abar[380] += az;
    abar[378] -= az;
  }
  if (const double az = abar[381]; az != 0.0) {
    abar[336] += az * v[41];
    abar[41] += az * v[336];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[448 + i];
        for (int j = 8; j < 12; ++j) half[i * 16 + j] += si * packed[100 + j];
      }
    }
    }
  }
  if (const double az = abar[380]; az != 0.0) {
    abar[336] += az * v[275];
    abar[275] += az * v[336];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[448 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[400 + j];
      }
    }
    }
  }
  if (const double az = abar[379]; az != 0.0) {
    abar[278] += az * v[337];
    abar[337] += az * v[278];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[424 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[460 + j];
      }
    }
    }
  }
  if (const double az = abar[378]; az != 0.0) {
    abar[264] += az * v[337];
    abar[337] += az * v[264];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 11; ++i) {
        const double si = s * packed[364 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[460 + j];
      }
    }
    }
  }
  if (const double az = abar[377]; az != 0.0) {
    abar[336] += az * v[355];
    abar[355] += az * v[336];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[448 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[472 + j];
      }
    }
    }
  }
  if (const double az = abar[376]; az != 0.0) {
    abar[264] += az * v[355];
    abar[355] += az * v[264];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 11; ++i) {
        const double si = s * packed[364 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[472 + j];
      }
    }
    }
  }
  if (const double az = abar[375]; az != 0.0) {
    abar[374] += az;
    abar[302] += az;
  }
  if (const double az = abar[374]; az != 0.0) {
    abar[321] += az;
    abar[312] += az;
  }
  if (const double az = abar[373]; az != 0.0) {
    abar[372] += az;
    abar[156] += az;
  }
  if (const double az = abar[372]; az != 0.0) {
    abar[371] += az;
    abar[162] += az;
  }
  if (const double az = abar[371]; az != 0.0) {
    abar[324] += az;
    abar[99] += az;
  }
  if (const double az = abar[370]; az != 0.0) {
    abar[369] += az;
    abar[190] += az;
  }
  if (const double az = abar[369]; az != 0.0) {
    abar[325] += az;
    abar[192] += az;
  }
  if (const double az = abar[368]; az != 0.0) {
    abar[367] += az;
    abar[219] += az;
  }
  if (const double az = abar[367]; az != 0.0) {
    abar[366] += az;
    abar[222] += az;
  }
  if (const double az = abar[366]; az != 0.0) {
    abar[331] += az;
    abar[102] += az;
  }
  if (const double az = abar[365]; az != 0.0) {
    abar[334] += az;
    abar[170] += az;
  }
  if (const double az = abar[364]; az != 0.0) {
    abar[240] += az;
    abar[339] += az;
  }
  if (const double az = abar[363]; az != 0.0) {
    abar[238] += az;
    abar[340] += az;
  }
  if (const double az = abar[362]; az != 0.0) {
    abar[258] += az;
    abar[341] += az;
  }
  if (const double az = abar[361]; az != 0.0) {
    abar[257] += az;
    abar[342] += az;
  }
  if (const double az = abar[360]; az != 0.0) {
    abar[255] += az;
    abar[343] += az;
  }
  if (const double az = abar[359]; az != 0.0) {
    abar[254] += az;
    abar[344] += az;
  }
  if (const double az = abar[358]; az != 0.0) {
    abar[176] += az;
    abar[354] += az;
  }
  if (const double az = abar[357]; az != 0.0) {
    abar[335] += az;
    abar[356] += az;
  }
  if (const double az = abar[356]; az != 0.0) {
    abar[277] += az * (0x1p+2);
  }
  if (const double az = abar[355]; az != 0.0) {
    abar[278] += az * (0x1.f48p+11);
  }
  if (const double az = abar[354]; az != 0.0) {
    abar[291] += az * (0x1.3333333333333p-2);
  }
  if (const double az = abar[353]; az != 0.0) {
    abar[291] += az * (-0x1.6b851eb851eb8p-1);
  }
  if (const double az = abar[352]; az != 0.0) {
    abar[291] += az * (-0x1.0eb851eb851ecp+2);
  }
  if (const double az = abar[351]; az != 0.0) {
    abar[291] += az * (-0x1.3333333333333p-2);
  }
  if (const double az = abar[350]; az != 0.0) {
    abar[291] += az * (-0x1.3333333333333p-2);
  }
  if (const double az = abar[349]; az != 0.0) {
    abar[297] += az * (-0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[348]; az != 0.0) {
    abar[300] += az * (0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[347]; az != 0.0) {
    abar[301] += az * (0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[346]; az != 0.0) {
    abar[311] += az * (0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[345]; az != 0.0) {
    abar[326] += az * (-0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[344]; az != 0.0) {
    abar[327] += az * (-0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[343]; az != 0.0) {
    abar[328] += az * (-0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[342]; az != 0.0) {
    abar[329] += az * (-0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[341]; az != 0.0) {
    abar[330] += az * (-0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[340]; az != 0.0) {
    abar[332] += az * (-0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[339]; az != 0.0) {
    abar[333] += az * (-0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[338]; az != 0.0) {
    abar[336] += az * (-0x1.16a9264e209ddp+3);
  }
  if (const double az = abar[337]; az != 0.0) {
    abar[336] += az * (0x1.4a5d2de3ef5p+13);
  }
  if (const double az = abar[336]; az != 0.0) {
    abar[268] += az;
    abar[197] -= az;
  }
  if (const double az = abar[335]; az != 0.0) {
    abar[269] += az;
    abar[285] -= az;
  }
  if (const double az = abar[334]; az != 0.0) {
    abar[286] += az;
    abar[270] -= az;
  }
  if (const double az = abar[333]; az != 0.0) {
    abar[306] += az;
    abar[294] -= az;
  }
  if (const double az = abar[332]; az != 0.0) {
    abar[308] += az;
    abar[296] -= az;
  }
  if (const double az = abar[331]; az != 0.0) {
    abar[304] += az;
    abar[314] -= az;
  }
  if (const double az = abar[330]; az != 0.0) {
    abar[315] += az;
    abar[305] -= az;
  }
  if (const double az = abar[329]; az != 0.0) {
    abar[293] += az;
    abar[316] -= az;
  }
  if (const double az = abar[328]; az != 0.0) {
    abar[317] += az;
    abar[307] -= az;
  }
  if (const double az = abar[327]; az != 0.0) {
    abar[295] += az;
    abar[318] -= az;
  }
  if (const double az = abar[326]; az != 0.0) {
    abar[319] += az;
    abar[309] -= az;
  }
  if (const double az = abar[325]; az != 0.0) {
    abar[313] += az;
    abar[322] -= az;
  }
  if (const double az = abar[324]; az != 0.0) {
    abar[323] += az;
    abar[303] -= az;
  }
  if (const double az = abar[323]; az != 0.0) {
    abar[70] += az * v[288];
    abar[288] += az * v[70];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 9; ++i) {
        const double si = s * packed[136 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[436 + j];
      }
    }
    }
  }
  if (const double az = abar[322]; az != 0.0) {
    abar[91] += az * v[288];
    abar[288] += az * v[91];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 7; ++i) {
        const double si = s * packed[192 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[436 + j];
      }
    }
    }
  }
  if (const double az = abar[321]; az != 0.0) {
    abar[288] += az * v[288];
    abar[288] += az * v[288];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[436 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[436 + j];
      }
    }
    }
  }
  if (const double az = abar[320]; az != 0.0) {
    abar[288] += az * v[288];
    abar[288] += az * v[288];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[436 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[436 + j];
      }
    }
    }
  }
  if (const double az = abar[319]; az != 0.0) {
    abar[288] += az * v[97];
    abar[97] += az * v[288];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[436 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[200 + j];
      }
    }
    }
  }
  if (const double az = abar[318]; az != 0.0) {
    abar[288] += az * v[179];
    abar[179] += az * v[288];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[436 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[288 + j];
      }
    }
    }
  }
  if (const double az = abar[317]; az != 0.0) {
    abar[288] += az * v[158];
    abar[158] += az * v[288];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[436 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[264 + j];
      }
    }
    }
  }
  if (const double az = abar[316]; az != 0.0) {
    abar[288] += az * v[180];
    abar[180] += az * v[288];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[436 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[292 + j];
      }
    }
    }
  }
  if (const double az = abar[315]; az != 0.0) {
    abar[288] += az * v[153];
    abar[153] += az * v[288];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[436 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[260 + j];
      }
    }
    }
  }
  if (const double az = abar[314]; az != 0.0) {
    abar[70] += az * v[289];
    abar[289] += az * v[70];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 9; ++i) {
        const double si = s * packed[136 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[440 + j];
      }
    }
    }
  }
  if (const double az = abar[313]; az != 0.0) {
    abar[71] += az * v[289];
    abar[289] += az * v[71];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 7; ++i) {
        const double si = s * packed[148 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[440 + j];
      }
    }
    }
  }
  if (const double az = abar[312]; az != 0.0) {
    abar[289] += az * v[289];
    abar[289] += az * v[289];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[440 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[440 + j];
      }
    }
    }
  }
  if (const double az = abar[311]; az != 0.0) {
    abar[289] += az * v[288];
    abar[288] += az * v[289];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[440 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[436 + j];
      }
    }
    }
  }
  if (const double az = abar[310]; az != 0.0) {
    abar[289] += az * v[289];
    abar[289] += az * v[289];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[440 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[440 + j];
      }
    }
    }
  }
  if (const double az = abar[309]; az != 0.0) {
    abar[289] += az * v[100];
    abar[100] += az * v[289];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[440 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[204 + j];
      }
    }
    }
  }
  if (const double az = abar[308]; az != 0.0) {
    abar[289] += az * v[179];
    abar[179] += az * v[289];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[440 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[288 + j];
      }
    }
    }
  }
  if (const double az = abar[307]; az != 0.0) {
    abar[289] += az * v[213];
    abar[213] += az * v[289];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[440 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[356 + j];
      }
    }
    }
  }
  if (const double az = abar[306]; az != 0.0) {
    abar[289] += az * v[180];
    abar[180] += az * v[289];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[440 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[292 + j];
      }
    }
    }
  }
  if (const double az = abar[305]; az != 0.0) {
    abar[289] += az * v[214];
    abar[214] += az * v[289];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[440 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[360 + j];
      }
    }
    }
  }
  if (const double az = abar[304]; az != 0.0) {
    abar[91] += az * v[292];
    abar[292] += az * v[91];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 7; ++i) {
        const double si = s * packed[192 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[444 + j];
      }
    }
    }
  }
  if (const double az = abar[303]; az != 0.0) {
    abar[71] += az * v[292];
    abar[292] += az * v[71];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 7; ++i) {
        const double si = s * packed[148 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[444 + j];
      }
    }
    }
  }
  if (const double az = abar[302]; az != 0.0) {
    abar[292] += az * v[292];
    abar[292] += az * v[292];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 2; ++i) {
        const double si = s * packed[444 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[444 + j];
      }
    }
    }
  }
  if (const double az = abar[301]; az != 0.0) {
    abar[292] += az * v[288];
    abar[288] += az * v[292];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 2; ++i) {
        const double si = s * packed[444 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[436 + j];
      }
    }
    }
  }
  if (const double az = abar[300]; az != 0.0) {
    abar[292] += az * v[289];
    abar[289] += az * v[292];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 2; ++i) {
        const double si = s * packed[444 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[440 + j];
      }
    }
    }
  }
  if (const double az = abar[299]; az != 0.0) {
    abar[292] += az * v[292];
    abar[292] += az * v[292];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 2; ++i) {
        const double si = s * packed[444 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[444 + j];
      }
    }
    }
  }
  if (const double az = abar[298]; az != 0.0) {
    abar[292] += az * v[97];
    abar[97] += az * v[292];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 2; ++i) {
        const double si = s * packed[444 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[200 + j];
      }
    }
    }
  }
  if (const double az = abar[297]; az != 0.0) {
    abar[292] += az * v[100];
    abar[100] += az * v[292];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 2; ++i) {
        const double si = s * packed[444 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[204 + j];
      }
    }
    }
  }
  if (const double az = abar[296]; az != 0.0) {
    abar[292] += az * v[158];
    abar[158] += az * v[292];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 2; ++i) {
        const double si = s * packed[444 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[264 + j];
      }
    }
    }
  }
  if (const double az = abar[295]; az != 0.0) {
    abar[292] += az * v[213];
    abar[213] += az * v[292];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 2; ++i) {
        const double si = s * packed[444 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[356 + j];
      }
    }
    }
  }
  if (const double az = abar[294]; az != 0.0) {
    abar[292] += az * v[153];
    abar[153] += az * v[292];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 2; ++i) {
        const double si = s * packed[444 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[260 + j];
      }
    }
    }
  }
  if (const double az = abar[293]; az != 0.0) {
    abar[292] += az * v[214];
    abar[214] += az * v[292];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 2; ++i) {
        const double si = s * packed[444 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[360 + j];
      }
    }
    }
  }
  if (const double az = abar[292]; az != 0.0) {
    abar[291] += az;
  }
  if (const double az = abar[291]; az != 0.0) {
    abar[290] += az;
  }
  if (const double az = abar[290]; az != 0.0) {
    abar[69] += az;
  }
  if (const double az = abar[289]; az != 0.0) {
    abar[104] += az;
  }
  if (const double az = abar[288]; az != 0.0) {
    abar[121] += az;
  }
  if (const double az = abar[287]; az != 0.0) {
    abar[241] += az;
  }
  if (const double az = abar[286]; az != 0.0) {
    abar[175] += az * v[273];
    abar[273] += az * v[175];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[268 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[388 + j];
      }
    }
    }
  }
  if (const double az = abar[285]; az != 0.0) {
    abar[183] += az * v[273];
    abar[273] += az * v[183];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 10; ++i) {
        const double si = s * packed[304 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[388 + j];
      }
    }
    }
  }
  if (const double az = abar[284]; az != 0.0) {
    abar[25] += az * v[277];
    abar[277] += az * v[25];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[72 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[412 + j];
      }
    }
    }
  }
  if (const double az = abar[283]; az != 0.0) {
    abar[38] += az * v[277];
    abar[277] += az * v[38];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[96 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[412 + j];
      }
    }
    }
  }
  if (const double az = abar[282]; az != 0.0) {
    abar[278] += az * v[41];
    abar[41] += az * v[278];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[424 + i];
        for (int j = 8; j < 12; ++j) half[i * 16 + j] += si * packed[100 + j];
      }
    }
    }
  }
  if (const double az = abar[281]; az != 0.0) {
    abar[278] += az * v[275];
    abar[275] += az * v[278];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[424 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[400 + j];
      }
    }
    }
  }
  if (const double az = abar[280]; az != 0.0) {
    abar[262] += az;
    abar[251] += az;
  }
  if (const double az = abar[279]; az != 0.0) {
    abar[265] += az;
    abar[173] += az;
  }
  if (const double az = abar[278]; az != 0.0) {
    abar[198] += az;
    abar[267] += az;
  }
  if (const double az = abar[277]; az != 0.0) {
    abar[224] += az;
    abar[271] += az;
  }
  if (const double az = abar[276]; az != 0.0) {
    abar[264] += az * (0x1.16a9264e209ddp+3);
  }
  if (const double az = abar[275]; az != 0.0) {
    abar[264] += az * (0x1.4a5d2de3ef5p+13);
  }
  if (const double az = abar[274]; az != 0.0) {
    abar[266] += az * (-0x1.c7ae147ae147bp+1);
  }
  if (const double az = abar[273]; az != 0.0) {
    abar[266] += az * (0x1.a7740da740da7p+9);
  }
  if (const double az = abar[272]; az != 0.0) {
    abar[266] += az * (-0x1.c7ae147ae147bp+2);
  }
  if (const double az = abar[271]; az != 0.0) {
    abar[266] += az * v[5];
    abar[5] += az * v[266];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[376 + i];
        for (int j = 8; j < 12; ++j) half[i * 16 + j] += si * packed[-4 + j];
      }
    }
    }
  }
  if (const double az = abar[270]; az != 0.0) {
    abar[266] += az * v[211];
    abar[211] += az * v[266];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[376 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[336 + j];
      }
    }
    }
  }
  if (const double az = abar[269]; az != 0.0) {
    abar[266] += az * v[201];
    abar[201] += az * v[266];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[376 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[316 + j];
      }
    }
    }
  }
  if (const double az = abar[268]; az != 0.0) {
    abar[25] += az * v[266];
    abar[266] += az * v[25];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[72 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[376 + j];
      }
    }
    }
  }
  if (const double az = abar[267]; az != 0.0) {
    abar[38] += az * v[266];
    abar[266] += az * v[38];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[96 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[376 + j];
      }
    }
    }
  }
  if (const double az = abar[266]; az != 0.0) {
    abar[106] += az;
    abar[148] -= az;
  }
  if (const double az = abar[265]; az != 0.0) {
    abar[150] += az;
    abar[147] -= az;
  }
  if (const double az = abar[264]; az != 0.0) {
    abar[183] += az;
    abar[4] -= az;
  }
  if (const double az = abar[263]; az != 0.0) {
    abar[185] += az;
    abar[226] -= az;
  }
  if (const double az = abar[262]; az != 0.0) {
    abar[227] += az;
    abar[186] -= az;
  }
  if (const double az = abar[261]; az != 0.0) {
    abar[225] += az;
    abar[228] -= az;
  }
  if (const double az = abar[260]; az != 0.0) {
    abar[64] += az;
    abar[242] += az;
  }
  if (const double az = abar[259]; az != 0.0) {
    abar[59] += az;
    abar[244] += az;
  }
  if (const double az = abar[258]; az != 0.0) {
    abar[165] += az;
    abar[246] += az;
  }
  if (const double az = abar[257]; az != 0.0) {
    abar[256] += az;
    abar[207] += az;
  }
  if (const double az = abar[256]; az != 0.0) {
    abar[193] += az;
    abar[247] += az;
  }
  if (const double az = abar[255]; az != 0.0) {
    abar[163] += az;
    abar[248] += az;
  }
  if (const double az = abar[254]; az != 0.0) {
    abar[253] += az;
    abar[209] += az;
  }
  if (const double az = abar[253]; az != 0.0) {
    abar[195] += az;
    abar[249] += az;
  }
  if (const double az = abar[252]; az != 0.0) {
    abar[212] += az * (0x1.3333333333333p-2);
  }
  if (const double az = abar[251]; az != 0.0) {
    abar[212] += az * (0x1.83126e978d4fdp-1);
  }
  if (const double az = abar[250]; az != 0.0) {
    abar[212] += az * (0x1.3333333333333p-1);
  }
  if (const double az = abar[249]; az != 0.0) {
    abar[213] += az * (0x1.3333333333333p-2);
  }
  if (const double az = abar[248]; az != 0.0) {
    abar[213] += az * (-0x1.0eb851eb851ecp+2);
  }
  if (const double az = abar[247]; az != 0.0) {
    abar[214] += az * (0x1.3333333333333p-2);
  }
  if (const double az = abar[246]; az != 0.0) {
    abar[214] += az * (-0x1.0eb851eb851ecp+2);
  }
  if (const double az = abar[245]; az != 0.0) {
    abar[229] += az * (-0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[244]; az != 0.0) {
    abar[231] += az * (-0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[243]; az != 0.0) {
    abar[232] += az * (-0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[242]; az != 0.0) {
    abar[234] += az * (-0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[241]; az != 0.0) {
    abar[236] += az * (-0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[240]; az != 0.0) {
    abar[239] += az;
    abar[166] += az;
  }
  if (const double az = abar[239]; az != 0.0) {
    abar[194] += az;
    abar[208] += az;
  }
  if (const double az = abar[238]; az != 0.0) {
    abar[237] += az;
    abar[164] += az;
  }
  if (const double az = abar[237]; az != 0.0) {
    abar[196] += az;
    abar[210] += az;
  }
  if (const double az = abar[236]; az != 0.0) {
    abar[235] += az;
    abar[188] += az;
  }
  if (const double az = abar[235]; az != 0.0) {
    abar[216] += az;
    abar[154] += az;
  }
  if (const double az = abar[234]; az != 0.0) {
    abar[233] += az;
    abar[189] += az;
  }
  if (const double az = abar[233]; az != 0.0) {
    abar[217] += az;
    abar[159] += az;
  }
  if (const double az = abar[232]; az != 0.0) {
    abar[218] += az;
    abar[155] += az;
  }
  if (const double az = abar[231]; az != 0.0) {
    abar[230] += az;
    abar[191] += az;
  }
  if (const double az = abar[230]; az != 0.0) {
    abar[220] += az;
    abar[160] += az;
  }
  if (const double az = abar[229]; az != 0.0) {
    abar[221] += az;
    abar[161] += az;
  }
  if (const double az = abar[228]; az != 0.0) {
    abar[175] += az * v[201];
    abar[201] += az * v[175];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[268 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[316 + j];
      }
    }
    }
  }
  if (const double az = abar[227]; az != 0.0) {
    abar[89] += az * v[204];
    abar[204] += az * v[89];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 9; ++i) {
        const double si = s * packed[176 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[328 + j];
      }
    }
    }
  }
  if (const double az = abar[226]; az != 0.0) {
    abar[135] += az * v[204];
    abar[204] += az * v[135];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 7; ++i) {
        const double si = s * packed[244 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[328 + j];
      }
    }
    }
  }
  if (const double az = abar[225]; az != 0.0) {
    abar[183] += az * v[211];
    abar[211] += az * v[183];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 10; ++i) {
        const double si = s * packed[304 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[336 + j];
      }
    }
    }
  }
  if (const double az = abar[224]; az != 0.0) {
    abar[24] += az * v[212];
    abar[212] += az * v[24];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[68 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[348 + j];
      }
    }
    }
  }
  if (const double az = abar[223]; az != 0.0) {
    abar[19] += az * v[212];
    abar[212] += az * v[19];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[52 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[348 + j];
      }
    }
    }
  }
  if (const double az = abar[222]; az != 0.0) {
    abar[213] += az * v[5];
    abar[5] += az * v[213];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[356 + i];
        for (int j = 8; j < 12; ++j) half[i * 16 + j] += si * packed[-4 + j];
      }
    }
    }
  }
  if (const double az = abar[221]; az != 0.0) {
    abar[213] += az * v[100];
    abar[100] += az * v[213];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[356 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[204 + j];
      }
    }
    }
  }
  if (const double az = abar[220]; az != 0.0) {
    abar[213] += az * v[213];
    abar[213] += az * v[213];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[356 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[356 + j];
      }
    }
    }
  }
  if (const double az = abar[219]; az != 0.0) {
    abar[214] += az * v[4];
    abar[4] += az * v[214];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[360 + i];
        for (int j = 8; j < 12; ++j) half[i * 16 + j] += si * packed[-8 + j];
      }
    }
    }
  }
  if (const double az = abar[218]; az != 0.0) {
    abar[214] += az * v[100];
    abar[100] += az * v[214];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[360 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[204 + j];
      }
    }
    }
  }
  if (const double az = abar[217]; az != 0.0) {
    abar[214] += az * v[213];
    abar[213] += az * v[214];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[360 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[356 + j];
      }
    }
    }
  }
  if (const double az = abar[216]; az != 0.0) {
    abar[214] += az * v[214];
    abar[214] += az * v[214];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[360 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[360 + j];
      }
    }
    }
  }
  if (const double az = abar[215]; az != 0.0) {
    abar[136] -= az;
  }
  if (const double az = abar[214]; az != 0.0) {
    abar[152] -= az;
  }
  if (const double az = abar[213]; az != 0.0) {
    abar[157] -= az;
  }
  if (const double az = abar[212]; az != 0.0) {
    abar[187] -= az;
  }
  if (const double az = abar[211]; az != 0.0) {
    abar[175] += az * (0x1p+2);
  }
  if (const double az = abar[210]; az != 0.0) {
    abar[179] += az * (0x1.0eb851eb851ecp+2);
  }
  if (const double az = abar[209]; az != 0.0) {
    abar[179] += az * (-0x1.6b851eb851eb8p-1);
  }
  if (const double az = abar[208]; az != 0.0) {
    abar[180] += az * (0x1.0eb851eb851ecp+2);
  }
  if (const double az = abar[207]; az != 0.0) {
    abar[180] += az * (-0x1.6b851eb851eb8p-1);
  }
  if (const double az = abar[206]; az != 0.0) {
    abar[181] += az * (-0x1.38e12f95585d1p-17);
  }
  if (const double az = abar[205]; az != 0.0) {
    abar[182] += az * (-0x1.3333333333333p-2);
  }
  if (const double az = abar[204]; az != 0.0) {
    abar[182] += az * (0x1.83126e978d4fdp-1);
  }
  if (const double az = abar[203]; az != 0.0) {
    abar[182] += az * (-0x1.3333333333333p-1);
  }
  if (const double az = abar[202]; az != 0.0) {
    abar[183] += az * (0x1.c7ae147ae147bp+1);
  }
  if (const double az = abar[201]; az != 0.0) {
    abar[183] += az * (0x1.a7740da740da7p+9);
  }
  if (const double az = abar[200]; az != 0.0) {
    abar[183] += az * (0x1.c7ae147ae147bp+2);
  }
  if (const double az = abar[199]; az != 0.0) {
    abar[175] += az * v[5];
    abar[5] += az * v[175];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 9; ++i) {
        const double si = s * packed[268 + i];
        for (int j = 8; j < 12; ++j) half[i * 16 + j] += si * packed[-4 + j];
      }
    }
    }
  }
  if (const double az = abar[198]; az != 0.0) {
    abar[25] += az * v[175];
    abar[175] += az * v[25];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[72 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[268 + j];
      }
    }
    }
  }
  if (const double az = abar[197]; az != 0.0) {
    abar[38] += az * v[175];
    abar[175] += az * v[38];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[96 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[268 + j];
      }
    }
    }
  }
  if (const double az = abar[196]; az != 0.0) {
    abar[23] += az * v[177];
    abar[177] += az * v[23];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[64 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[280 + j];
      }
    }
    }
  }
  if (const double az = abar[195]; az != 0.0) {
    abar[39] += az * v[177];
    abar[177] += az * v[39];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[100 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[280 + j];
      }
    }
    }
  }
  if (const double az = abar[194]; az != 0.0) {
    abar[23] += az * v[178];
    abar[178] += az * v[23];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[64 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[284 + j];
      }
    }
    }
  }
  if (const double az = abar[193]; az != 0.0) {
    abar[39] += az * v[178];
    abar[178] += az * v[39];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[100 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[284 + j];
      }
    }
    }
  }
  if (const double az = abar[192]; az != 0.0) {
    abar[179] += az * v[5];
    abar[5] += az * v[179];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 2; ++i) {
        const double si = s * packed[288 + i];
        for (int j = 8; j < 12; ++j) half[i * 16 + j] += si * packed[-4 + j];
      }
    }
    }
  }
  if (const double az = abar[191]; az != 0.0) {
    abar[179] += az * v[179];
    abar[179] += az * v[179];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 2; ++i) {
        const double si = s * packed[288 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[288 + j];
      }
    }
    }
  }
  if (const double az = abar[190]; az != 0.0) {
    abar[180] += az * v[4];
    abar[4] += az * v[180];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 2; ++i) {
        const double si = s * packed[292 + i];
        for (int j = 8; j < 12; ++j) half[i * 16 + j] += si * packed[-8 + j];
      }
    }
    }
  }
  if (const double az = abar[189]; az != 0.0) {
    abar[180] += az * v[179];
    abar[179] += az * v[180];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 2; ++i) {
        const double si = s * packed[292 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[288 + j];
      }
    }
    }
  }
  if (const double az = abar[188]; az != 0.0) {
    abar[180] += az * v[180];
    abar[180] += az * v[180];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 2; ++i) {
        const double si = s * packed[292 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[292 + j];
      }
    }
    }
  }
  if (const double az = abar[187]; az != 0.0) {
    abar[182] += az * v[40];
    abar[40] += az * v[182];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 7; ++i) {
        const double si = s * packed[296 + i];
        for (int j = 4; j < 8; ++j) half[i * 16 + j] += si * packed[100 + j];
      }
    }
    }
  }
  if (const double az = abar[186]; az != 0.0) {
    abar[182] += az * v[120];
    abar[120] += az * v[182];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 7; ++i) {
        const double si = s * packed[296 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[216 + j];
      }
    }
    }
  }
  if (const double az = abar[185]; az != 0.0) {
    abar[182] += az * v[138];
    abar[138] += az * v[182];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 7; ++i) {
        const double si = s * packed[296 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[252 + j];
      }
    }
    }
  }
  if (const double az = abar[184]; az != 0.0) {
    abar[61] += az;
    abar[81] += az;
  }
  if (const double az = abar[183]; az != 0.0) {
    abar[182] += az;
    abar[5] += az;
  }
  if (const double az = abar[182]; az != 0.0) {
    abar[86] += az;
    abar[93] += az;
  }
  if (const double az = abar[181]; az != 0.0) {
    abar[101] += az;
    abar[98] += az;
  }
  if (const double az = abar[180]; az != 0.0) {
    abar[56] += az;
    abar[125] += az;
  }
  if (const double az = abar[179]; az != 0.0) {
    abar[66] += az;
    abar[127] += az;
  }
  if (const double az = abar[178]; az != 0.0) {
    abar[64] += az;
    abar[140] += az;
  }
  if (const double az = abar[177]; az != 0.0) {
    abar[59] += az;
    abar[141] += az;
  }
  if (const double az = abar[176]; az != 0.0) {
    abar[146] += az;
    abar[111] += az;
  }
  if (const double az = abar[175]; az != 0.0) {
    abar[149] += az;
    abar[105] += az;
  }
  if (const double az = abar[174]; az != 0.0) {
    abar[151] += az * (-0x1.3333333333333p-2);
  }
  if (const double az = abar[173]; az != 0.0) {
    abar[151] += az * (0x1.83126e978d4fdp-1);
  }
  if (const double az = abar[172]; az != 0.0) {
    abar[151] += az * (-0x1.3333333333333p-1);
  }
  if (const double az = abar[171]; az != 0.0) {
    abar[151] += az * (0x1.c7ae147ae147bp+1);
  }
  if (const double az = abar[170]; az != 0.0) {
    abar[151] += az * (0x1.a7740da740da7p+9);
  }
  if (const double az = abar[169]; az != 0.0) {
    abar[151] += az * (0x1.c7ae147ae147bp+2);
  }
  if (const double az = abar[168]; az != 0.0) {
    abar[151] += az * (0x1.16a9264e209ddp+3);
  }
  if (const double az = abar[167]; az != 0.0) {
    abar[151] += az * (0x1.4a5d2de3ef5p+13);
  }
  if (const double az = abar[166]; az != 0.0) {
    abar[153] += az * (-0x1.3333333333333p-2);
  }
  if (const double az = abar[165]; az != 0.0) {
    abar[153] += az * (0x1.6b851eb851eb8p-1);
  }
  if (const double az = abar[164]; az != 0.0) {
    abar[158] += az * (-0x1.3333333333333p-2);
  }
  if (const double az = abar[163]; az != 0.0) {
    abar[158] += az * (0x1.6b851eb851eb8p-1);
  }
  if (const double az = abar[162]; az != 0.0) {
    abar[158] += az * v[5];
    abar[5] += az * v[158];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[264 + i];
        for (int j = 8; j < 12; ++j) half[i * 16 + j] += si * packed[-4 + j];
      }
    }
    }
  }
  if (const double az = abar[161]; az != 0.0) {
    abar[158] += az * v[97];
    abar[97] += az * v[158];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[264 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[200 + j];
      }
    }
    }
  }
  if (const double az = abar[160]; az != 0.0) {
    abar[158] += az * v[158];
    abar[158] += az * v[158];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[264 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[264 + j];
      }
    }
    }
  }
  if (const double az = abar[159]; az != 0.0) {
    abar[153] += az * v[158];
    abar[158] += az * v[153];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[260 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[264 + j];
      }
    }
    }
  }
  if (const double az = abar[158]; az != 0.0) {
    abar[23] += az * v[133];
    abar[133] += az * v[23];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[64 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[236 + j];
      }
    }
    }
  }
  if (const double az = abar[157]; az != 0.0) {
    abar[39] += az * v[133];
    abar[133] += az * v[39];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[100 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[236 + j];
      }
    }
    }
  }
  if (const double az = abar[156]; az != 0.0) {
    abar[153] += az * v[4];
    abar[4] += az * v[153];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[260 + i];
        for (int j = 8; j < 12; ++j) half[i * 16 + j] += si * packed[-8 + j];
      }
    }
    }
  }
  if (const double az = abar[155]; az != 0.0) {
    abar[153] += az * v[97];
    abar[97] += az * v[153];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[260 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[200 + j];
      }
    }
    }
  }
  if (const double az = abar[154]; az != 0.0) {
    abar[153] += az * v[153];
    abar[153] += az * v[153];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[260 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[260 + j];
      }
    }
    }
  }
  if (const double az = abar[153]; az != 0.0) {
    abar[23] += az * v[134];
    abar[134] += az * v[23];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[64 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[240 + j];
      }
    }
    }
  }
  if (const double az = abar[152]; az != 0.0) {
    abar[39] += az * v[134];
    abar[134] += az * v[39];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[100 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[240 + j];
      }
    }
    }
  }
  if (const double az = abar[151]; az != 0.0) {
    abar[135] += az * v[40];
    abar[40] += az * v[135];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 7; ++i) {
        const double si = s * packed[244 + i];
        for (int j = 4; j < 8; ++j) half[i * 16 + j] += si * packed[100 + j];
      }
    }
    }
  }
  if (const double az = abar[150]; az != 0.0) {
    abar[135] += az * v[120];
    abar[120] += az * v[135];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 7; ++i) {
        const double si = s * packed[244 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[216 + j];
      }
    }
    }
  }
  if (const double az = abar[149]; az != 0.0) {
    abar[24] += az * v[135];
    abar[135] += az * v[24];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[68 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[244 + j];
      }
    }
    }
  }
  if (const double az = abar[148]; az != 0.0) {
    abar[19] += az * v[135];
    abar[135] += az * v[19];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[52 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[244 + j];
      }
    }
    }
  }
  if (const double az = abar[147]; az != 0.0) {
    abar[89] += az * v[138];
    abar[138] += az * v[89];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 9; ++i) {
        const double si = s * packed[176 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[252 + j];
      }
    }
    }
  }
  if (const double az = abar[146]; az != 0.0) {
    abar[121] += az * (0x1.6b851eb851eb8p-1);
  }
  if (const double az = abar[145]; az != 0.0) {
    abar[121] += az * (-0x1.6b851eb851eb8p-1);
  }
  if (const double az = abar[144]; az != 0.0) {
    abar[121] += az * (-0x1.6b851eb851eb8p-1);
  }
  if (const double az = abar[143]; az != 0.0) {
    abar[121] += az * (-0x1.0eb851eb851ecp+2);
  }
  if (const double az = abar[142]; az != 0.0) {
    abar[121] += az * (-0x1.3333333333333p-2);
  }
  if (const double az = abar[141]; az != 0.0) {
    abar[133] += az * (-0x1.3333333333333p-1);
  }
  if (const double az = abar[140]; az != 0.0) {
    abar[134] += az * (-0x1.3333333333333p-1);
  }
  if (const double az = abar[139]; az != 0.0) {
    abar[135] += az * (0x1.3333333333333p-2);
  }
  if (const double az = abar[138]; az != 0.0) {
    abar[135] += az * (0x1.83126e978d4fdp-1);
  }
  if (const double az = abar[137]; az != 0.0) {
    abar[135] += az * (0x1.3333333333333p-1);
  }
  if (const double az = abar[136]; az != 0.0) {
    abar[92] += az;
    abar[36] -= az;
  }
  if (const double az = abar[135]; az != 0.0) {
    abar[94] += az;
    abar[85] -= az;
  }
  if (const double az = abar[134]; az != 0.0) {
    abar[126] += az;
    abar[55] -= az;
  }
  if (const double az = abar[133]; az != 0.0) {
    abar[128] += az;
    abar[65] -= az;
  }
  if (const double az = abar[132]; az != 0.0) {
    abar[129] += az;
    abar[95] -= az;
  }
  if (const double az = abar[131]; az != 0.0) {
    abar[96] += az;
    abar[130] -= az;
  }
  if (const double az = abar[130]; az != 0.0) {
    abar[70] += az * v[118];
    abar[118] += az * v[70];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 9; ++i) {
        const double si = s * packed[136 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[208 + j];
      }
    }
    }
  }
  if (const double az = abar[129]; az != 0.0) {
    abar[71] += az * v[118];
    abar[118] += az * v[71];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 7; ++i) {
        const double si = s * packed[148 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[208 + j];
      }
    }
    }
  }
  if (const double az = abar[128]; az != 0.0) {
    abar[24] += az * v[123];
    abar[123] += az * v[24];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[68 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[228 + j];
      }
    }
    }
  }
  if (const double az = abar[127]; az != 0.0) {
    abar[19] += az * v[123];
    abar[123] += az * v[19];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[52 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[228 + j];
      }
    }
    }
  }
  if (const double az = abar[126]; az != 0.0) {
    abar[24] += az * v[124];
    abar[124] += az * v[24];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[68 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[232 + j];
      }
    }
    }
  }
  if (const double az = abar[125]; az != 0.0) {
    abar[19] += az * v[124];
    abar[124] += az * v[19];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[52 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[232 + j];
      }
    }
    }
  }
  if (const double az = abar[124]; az != 0.0) {
    abar[42] -= az;
  }
  if (const double az = abar[123]; az != 0.0) {
    abar[43] -= az;
  }
  if (const double az = abar[122]; az != 0.0) {
    abar[87] -= az;
  }
  if (const double az = abar[121]; az != 0.0) {
    abar[103] -= az;
  }
  if (const double az = abar[120]; az != 0.0) {
    abar[89] += az * (0x1.83126e978d4fep-2);
  }
  if (const double az = abar[119]; az != 0.0) {
    abar[90] += az * (-0x1.3333333333333p-1);
  }
  if (const double az = abar[118]; az != 0.0) {
    abar[91] += az * (0x1.c307dep+19);
  }
  if (const double az = abar[117]; az != 0.0) {
    abar[91] += az * (0x1.3333333333333p-2);
  }
  if (const double az = abar[116]; az != 0.0) {
    abar[91] += az * (-0x1.6b851eb851eb8p-1);
  }
  if (const double az = abar[115]; az != 0.0) {
    abar[97] += az * (-0x1.3333333333333p-2);
  }
  if (const double az = abar[114]; az != 0.0) {
    abar[97] += az * (0x1.6b851eb851eb8p-1);
  }
  if (const double az = abar[113]; az != 0.0) {
    abar[100] += az * (0x1.3333333333333p-2);
  }
  if (const double az = abar[112]; az != 0.0) {
    abar[100] += az * (-0x1.0eb851eb851ecp+2);
  }
  if (const double az = abar[111]; az != 0.0) {
    abar[104] += az * (0x1.0eb851eb851ecp+2);
  }
  if (const double az = abar[110]; az != 0.0) {
    abar[104] += az * (-0x1.6b851eb851eb8p-1);
  }
  if (const double az = abar[109]; az != 0.0) {
    abar[104] += az * (-0x1.0eb851eb851ecp+2);
  }
  if (const double az = abar[108]; az != 0.0) {
    abar[104] += az * (-0x1.0eb851eb851ecp+2);
  }
  if (const double az = abar[107]; az != 0.0) {
    abar[104] += az * (-0x1.3333333333333p-2);
  }
  if (const double az = abar[106]; az != 0.0) {
    abar[24] += az * v[89];
    abar[89] += az * v[24];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[68 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[176 + j];
      }
    }
    }
  }
  if (const double az = abar[105]; az != 0.0) {
    abar[19] += az * v[89];
    abar[89] += az * v[19];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[52 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[176 + j];
      }
    }
    }
  }
  if (const double az = abar[104]; az != 0.0) {
    abar[23] += az * v[90];
    abar[90] += az * v[23];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[64 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[188 + j];
      }
    }
    }
  }
  if (const double az = abar[103]; az != 0.0) {
    abar[39] += az * v[90];
    abar[90] += az * v[39];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[100 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[188 + j];
      }
    }
    }
  }
  if (const double az = abar[102]; az != 0.0) {
    abar[100] += az * v[6];
    abar[6] += az * v[100];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[204 + i];
        for (int j = 4; j < 8; ++j) half[i * 16 + j] += si * packed[4 + j];
      }
    }
    }
  }
  if (const double az = abar[101]; az != 0.0) {
    abar[100] += az * v[100];
    abar[100] += az * v[100];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[204 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[204 + j];
      }
    }
    }
  }
  if (const double az = abar[100]; az != 0.0) {
    abar[23] += az * v[90];
    abar[90] += az * v[23];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[64 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[188 + j];
      }
    }
    }
  }
  if (const double az = abar[99]; az != 0.0) {
    abar[97] += az * v[6];
    abar[6] += az * v[97];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[200 + i];
        for (int j = 4; j < 8; ++j) half[i * 16 + j] += si * packed[4 + j];
      }
    }
    }
  }
  if (const double az = abar[98]; az != 0.0) {
    abar[97] += az * v[97];
    abar[97] += az * v[97];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 3; ++i) {
        const double si = s * packed[200 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[200 + j];
      }
    }
    }
  }
  if (const double az = abar[97]; az != 0.0) {
    abar[39] += az * v[90];
    abar[90] += az * v[39];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[100 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[188 + j];
      }
    }
    }
  }
  if (const double az = abar[96]; az != 0.0) {
    abar[91] += az * v[77];
    abar[77] += az * v[91];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 7; ++i) {
        const double si = s * packed[192 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[164 + j];
      }
    }
    }
  }
  if (const double az = abar[95]; az != 0.0) {
    abar[91] += az * v[74];
    abar[74] += az * v[91];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 7; ++i) {
        const double si = s * packed[192 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[156 + j];
      }
    }
    }
  }
  if (const double az = abar[94]; az != 0.0) {
    abar[23] += az * v[91];
    abar[91] += az * v[23];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[64 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[192 + j];
      }
    }
    }
  }
  if (const double az = abar[93]; az != 0.0) {
    abar[39] += az * v[91];
    abar[91] += az * v[39];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[100 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[192 + j];
      }
    }
    }
  }
  if (const double az = abar[92]; az != 0.0) {
    abar[7] += az * v[91];
    abar[91] += az * v[7];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 8; i < 9; ++i) {
        const double si = s * packed[4 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[192 + j];
      }
    }
    }
  }
  if (const double az = abar[91]; az != 0.0) {
    abar[26] += az;
    abar[28] -= az;
  }
  if (const double az = abar[90]; az != 0.0) {
    abar[68] += az;
    abar[57] -= az;
  }
  if (const double az = abar[89]; az != 0.0) {
    abar[70] += az;
    abar[6] -= az;
  }
  if (const double az = abar[88]; az != 0.0) {
    abar[83] += az;
    abar[82] -= az;
  }
  if (const double az = abar[87]; az != 0.0) {
    abar[35] += az;
    abar[84] -= az;
  }
  if (const double az = abar[86]; az != 0.0) {
    abar[23] += az * v[71];
    abar[71] += az * v[23];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[64 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[148 + j];
      }
    }
    }
  }
  if (const double az = abar[85]; az != 0.0) {
    abar[39] += az * v[71];
    abar[71] += az * v[39];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[100 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[148 + j];
      }
    }
    }
  }
  if (const double az = abar[84]; az != 0.0) {
    abar[7] += az * v[71];
    abar[71] += az * v[7];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 8; i < 9; ++i) {
        const double si = s * packed[4 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[148 + j];
      }
    }
    }
  }
  if (const double az = abar[83]; az != 0.0) {
    abar[70] += az * v[74];
    abar[74] += az * v[70];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 9; ++i) {
        const double si = s * packed[136 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[156 + j];
      }
    }
    }
  }
  if (const double az = abar[82]; az != 0.0) {
    abar[71] += az * v[77];
    abar[77] += az * v[71];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 7; ++i) {
        const double si = s * packed[148 + i];
        for (int j = 0; j < 12; ++j) half[i * 16 + j] += si * packed[164 + j];
      }
    }
    }
  }
  if (const double az = abar[81]; az != 0.0) {
    abar[80] += az * (0x1p+1);
  }
  if (const double az = abar[80]; az != 0.0) {
    abar[69] += az * (0x1.3333333333333p-1);
  }
  if (const double az = abar[79]; az != 0.0) {
    abar[69] += az * (-0x1.3333333333333p-1);
  }
  if (const double az = abar[78]; az != 0.0) {
    abar[69] += az * (-0x1.3333333333333p-1);
  }
  if (const double az = abar[77]; az != 0.0) {
    abar[70] += az * (0x1.7feea77051eb7p+23);
  }
  if (const double az = abar[76]; az != 0.0) {
    abar[70] += az * (-0x1.0eb851eb851ecp+2);
  }
  if (const double az = abar[75]; az != 0.0) {
    abar[70] += az * (0x1.6b851eb851eb8p-1);
  }
  if (const double az = abar[74]; az != 0.0) {
    abar[71] += az * (0x1.7a29655051eb7p+23);
  }
  if (const double az = abar[73]; az != 0.0) {
    abar[71] += az * (-0x1.3333333333333p-2);
  }
  if (const double az = abar[72]; az != 0.0) {
    abar[71] += az * (0x1.0eb851eb851ecp+2);
  }
  if (const double az = abar[71]; az != 0.0) {
    abar[29] += az;
    abar[30] += az;
  }
  if (const double az = abar[70]; az != 0.0) {
    abar[31] += az;
    abar[7] += az;
  }
  if (const double az = abar[69]; az != 0.0) {
    abar[58] += az;
    abar[67] += az;
  }
  if (const double az = abar[68]; az != 0.0) {
    abar[24] += az * v[63];
    abar[63] += az * v[24];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[68 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[132 + j];
      }
    }
    }
  }
  if (const double az = abar[67]; az != 0.0) {
    abar[19] += az * v[63];
    abar[63] += az * v[19];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[52 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[132 + j];
      }
    }
    }
  }
  if (const double az = abar[66]; az != 0.0) {
    abar[24] += az * v[63];
    abar[63] += az * v[24];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[68 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[132 + j];
      }
    }
    }
  }
  if (const double az = abar[65]; az != 0.0) {
    abar[19] += az * v[63];
    abar[63] += az * v[19];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[52 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[132 + j];
      }
    }
    }
  }
  if (const double az = abar[64]; az != 0.0) {
    abar[46] += az;
  }
  if (const double az = abar[63]; az != 0.0) {
    abar[62] += az;
  }
  if (const double az = abar[62]; az != 0.0) {
    abar[47] += az;
  }
  if (const double az = abar[61]; az != 0.0) {
    abar[60] += az;
  }
  if (const double az = abar[60]; az != 0.0) {
    abar[59] += az;
  }
  if (const double az = abar[59]; az != 0.0) {
    abar[51] += az;
  }
  if (const double az = abar[58]; az != 0.0) {
    abar[24] += az * v[43];
    abar[43] += az * v[24];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[68 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[112 + j];
      }
    }
    }
  }
  if (const double az = abar[57]; az != 0.0) {
    abar[19] += az * v[43];
    abar[43] += az * v[19];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[52 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[112 + j];
      }
    }
    }
  }
  if (const double az = abar[56]; az != 0.0) {
    abar[24] += az * v[45];
    abar[45] += az * v[24];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[68 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[116 + j];
      }
    }
    }
  }
  if (const double az = abar[55]; az != 0.0) {
    abar[19] += az * v[45];
    abar[45] += az * v[19];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[52 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[116 + j];
      }
    }
    }
  }
  if (const double az = abar[54]; az != 0.0) {
    abar[10] += az * (0x1p+1);
  }
  if (const double az = abar[53]; az != 0.0) {
    abar[11] += az * (0x1p+1);
  }
  if (const double az = abar[52]; az != 0.0) {
    abar[12] += az * (0x1p+1);
  }
  if (const double az = abar[51]; az != 0.0) {
    abar[50] += az * (0x1p+1);
  }
  if (const double az = abar[50]; az != 0.0) {
    abar[47] += az * (0x1.c7ae147ae147bp+2);
  }
  if (const double az = abar[49]; az != 0.0) {
    abar[47] += az * (-0x1.c7ae147ae147bp+2);
  }
  if (const double az = abar[48]; az != 0.0) {
    abar[47] += az * (-0x1.c7ae147ae147bp+2);
  }
  if (const double az = abar[47]; az != 0.0) {
    abar[25] += az * (0x1.6f60000000001p+14);
  }
  if (const double az = abar[46]; az != 0.0) {
    abar[45] += az * (0x1.c7ae147ae147bp+2);
  }
  if (const double az = abar[45]; az != 0.0) {
    abar[25] += az * (-0x1.6f60000000001p+14);
  }
  if (const double az = abar[44]; az != 0.0) {
    abar[43] += az * (-0x1.c7ae147ae147bp+2);
  }
  if (const double az = abar[43]; az != 0.0) {
    abar[38] += az * (0x1.6f60000000001p+14);
  }
  if (const double az = abar[42]; az != 0.0) {
    abar[38] += az * (-0x1.6f60000000001p+14);
  }
  if (const double az = abar[41]; az != 0.0) {
    abar[4] -= az;
  }
  if (const double az = abar[40]; az != 0.0) {
    abar[6] -= az;
  }
  if (const double az = abar[39]; az != 0.0) {
    abar[18] -= az;
  }
  if (const double az = abar[38]; az != 0.0) {
    abar[20] -= az;
  }
  if (const double az = abar[37]; az != 0.0) {
    abar[33] -= az;
  }
  if (const double az = abar[36]; az != 0.0) {
    abar[22] += az * v[34];
    abar[34] += az * v[22];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 5; i < 6; ++i) {
        const double si = s * packed[56 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[88 + j];
      }
    }
    }
  }
  if (const double az = abar[35]; az != 0.0) {
    abar[17] += az * v[34];
    abar[34] += az * v[17];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 5; i < 6; ++i) {
        const double si = s * packed[44 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[88 + j];
      }
    }
    }
  }
  if (const double az = abar[34]; az != 0.0) {
    abar[16] += az * v[32];
    abar[32] += az * v[16];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 4; ++i) {
        const double si = s * packed[44 + i];
        for (int j = 4; j < 8; ++j) half[i * 16 + j] += si * packed[80 + j];
      }
    }
    }
  }
  if (const double az = abar[33]; az != 0.0) {
    abar[21] += az * v[32];
    abar[32] += az * v[21];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 4; ++i) {
        const double si = s * packed[56 + i];
        for (int j = 4; j < 8; ++j) half[i * 16 + j] += si * packed[80 + j];
      }
    }
    }
  }
  if (const double az = abar[32]; az != 0.0) {
    abar[9] += az * v[8];
    abar[8] += az * v[9];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 4; i < 5; ++i) {
        const double si = s * packed[16 + i];
        for (int j = 4; j < 8; ++j) half[i * 16 + j] += si * packed[12 + j];
      }
    }
    }
  }
  if (const double az = abar[31]; az != 0.0) {
    abar[16] += az * v[9];
    abar[9] += az * v[16];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 4; ++i) {
        const double si = s * packed[44 + i];
        for (int j = 4; j < 8; ++j) half[i * 16 + j] += si * packed[16 + j];
      }
    }
    }
  }
  if (const double az = abar[30]; az != 0.0) {
    abar[17] += az * v[8];
    abar[8] += az * v[17];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 5; i < 6; ++i) {
        const double si = s * packed[44 + i];
        for (int j = 4; j < 8; ++j) half[i * 16 + j] += si * packed[12 + j];
      }
    }
    }
  }
  if (const double az = abar[29]; az != 0.0) {
    abar[22] += az * v[27];
    abar[27] += az * v[22];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 5; i < 6; ++i) {
        const double si = s * packed[56 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[76 + j];
      }
    }
    }
  }
  if (const double az = abar[28]; az != 0.0) {
    abar[17] += az * v[27];
    abar[27] += az * v[17];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 5; i < 6; ++i) {
        const double si = s * packed[44 + i];
        for (int j = 0; j < 8; ++j) half[i * 16 + j] += si * packed[76 + j];
      }
    }
    }
  }
  if (const double az = abar[27]; az != 0.0) {
    abar[21] += az * v[9];
    abar[9] += az * v[21];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 3; i < 4; ++i) {
        const double si = s * packed[56 + i];
        for (int j = 4; j < 8; ++j) half[i * 16 + j] += si * packed[16 + j];
      }
    }
    }
  }
  if (const double az = abar[26]; az != 0.0) {
    abar[22] += az * v[8];
    abar[8] += az * v[22];
    {
    const double s = az;
    if (s != 0.0) {
      for (int i = 5; i < 6; ++i) {
        const double si = s * packed[56 + i];
        for (int j = 4; j < 8; ++j) half[i * 16 + j] += si * packed[12 + j];
      }
    }
    }
  }
  if (const double az = abar[25]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kCos, 10, -1, (0x0p+0)};
    const TapePartials d = tape_partials(n, v, 25);
    abar[10] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[24 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[24 + j];
      }
    }
    }
  }
  if (const double az = abar[24]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kCos, 11, -1, (0x0p+0)};
    const TapePartials d = tape_partials(n, v, 24);
    abar[11] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[28 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[28 + j];
      }
    }
    }
  }
  if (const double az = abar[23]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kCos, 12, -1, (0x0p+0)};
    const TapePartials d = tape_partials(n, v, 23);
    abar[12] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[32 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[32 + j];
      }
    }
    }
  }
  if (const double az = abar[22]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kCos, 13, -1, (0x0p+0)};
    const TapePartials d = tape_partials(n, v, 22);
    abar[13] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 5; i < 6; ++i) {
        const double si = s * packed[32 + i];
        for (int j = 4; j < 8; ++j) half[i * 16 + j] += si * packed[32 + j];
      }
    }
    }
  }
  if (const double az = abar[21]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kCos, 14, -1, (0x0p+0)};
    const TapePartials d = tape_partials(n, v, 21);
    abar[14] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 3; i < 4; ++i) {
        const double si = s * packed[40 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[40 + j];
      }
    }
    }
  }
  if (const double az = abar[20]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kSin, 10, -1, (0x0p+0)};
    const TapePartials d = tape_partials(n, v, 20);
    abar[10] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 1; i < 2; ++i) {
        const double si = s * packed[24 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[24 + j];
      }
    }
    }
  }
  if (const double az = abar[19]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kSin, 11, -1, (0x0p+0)};
    const TapePartials d = tape_partials(n, v, 19);
    abar[11] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 0; i < 1; ++i) {
        const double si = s * packed[28 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[28 + j];
      }
    }
    }
  }
  if (const double az = abar[18]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kSin, 12, -1, (0x0p+0)};
    const TapePartials d = tape_partials(n, v, 18);
    abar[12] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 2; i < 3; ++i) {
        const double si = s * packed[32 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[32 + j];
      }
    }
    }
  }
  if (const double az = abar[17]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kSin, 13, -1, (0x0p+0)};
    const TapePartials d = tape_partials(n, v, 17);
    abar[13] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 5; i < 6; ++i) {
        const double si = s * packed[32 + i];
        for (int j = 4; j < 8; ++j) half[i * 16 + j] += si * packed[32 + j];
      }
    }
    }
  }
  if (const double az = abar[16]; az != 0.0) {
    static constexpr TapeNode n{TapeOp::kSin, 14, -1, (0x0p+0)};
    const TapePartials d = tape_partials(n, v, 16);
    abar[14] += az * d.a;
    {
    const double s = 0.5 * az * d.aa;
    if (s != 0.0) {
      for (int i = 3; i < 4; ++i) {
        const double si = s * packed[40 + i];
        for (int j = 0; j < 4; ++j) half[i * 16 + j] += si * packed[40 + j];
      }
    }
    }
  }
}

const dcol::ad::CompiledTapeRegistration registration({4904229796061476188ull, 1, 16, 925, 1384, &forward, &hessian});

}  // namespace
// clang-format on
