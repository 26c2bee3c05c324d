// tests/unit/EvaluatorTest.cpp — evaluators (GL 1.5 §5.1). Bezier*: our Horner and de Casteljau
// arithmetic against values recorded from the reference (Mesa 22.3.6 llvmpipe, through feedback:
// texture coordinates of GL_4D_COLOR_TEXTURE pass evaluated values through exactly; normals via
// GL_NORMAL_MAP texgen, AUTO_NORMAL points via GL_OBJECT_LINEAR texgen), bit for bit. The control
// points and parameters come from the small generator below, the same one the recording used.
// Api*: argument errors in the reference's order, initial maps, glGetMap conversions, and that
// evaluated values never become current.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "GLTestUtil.h"
#include "eval/Bezier.h"
#include "eval/EvalState.h"
#include "state/Context.h"

namespace {

using gltest::Context;

#define EXPECT_GL_ERROR(e) EXPECT_EQ(glGetError(), GLenum(e)) << "after line " << __LINE__

// The recording's generator: multiples of 1/8192 in [-0.5, 0.5], exact in float.
struct Rng {
  uint32_t s;
  float next() {
    s = s * 1664525u + 1013904223u;
    return float(int((s >> 8) % 8193) - 4096) / 8192.0f;
  }
};

// kind 0: MAP1_TEXTURE_COORD_4 (Horner curve); 1: MAP2_TEXTURE_COORD_4 (Horner surface);
// 2/3: MAP2_VERTEX_3 with AUTO_NORMAL, normal/point; 4/5: MAP2_VERTEX_4 with AUTO_NORMAL,
// normal/point (x, y, z, w).
struct Golden {
  int caseNo, kind, uorder, vorder, sample;
  float expect[4];
};
const Golden kGolden[] = {
    {0, 0, 1, 1, 0, {-0x1.ecep-2, 0x1.21p-4, 0x1.428p-2, -0x1.73p-2}},
    {0, 0, 1, 1, 1, {-0x1.ecep-2, 0x1.21p-4, 0x1.428p-2, -0x1.73p-2}},
    {0, 0, 1, 1, 2, {-0x1.ecep-2, 0x1.21p-4, 0x1.428p-2, -0x1.73p-2}},
    {0, 0, 1, 1, 3, {-0x1.ecep-2, 0x1.21p-4, 0x1.428p-2, -0x1.73p-2}},
    {1, 0, 2, 1, 0, {-0x1.c0397p-4, 0x1.94eea8p-4, -0x1.76fadcp-3, -0x1.693424p-3}},
    {1, 0, 2, 1, 1, {0x1.42c35ap-4, 0x1.4c72ap-4, -0x1.f781dcp-3, 0x1.90bfa8p-4}},
    {1, 0, 2, 1, 2, {0x1.09f104p-3, 0x1.38c98ep-4, -0x1.0d2f2ep-2, 0x1.60b1d6p-3}},
    {1, 0, 2, 1, 3, {-0x1.542d68p-3, 0x1.aac18ap-4, -0x1.50485cp-3, -0x1.09247p-2}},
    {2, 0, 3, 1, 0, {-0x1.3793cap-2, -0x1.886d6cp-4, -0x1.37d32ap-2, 0x1.616a98p-4}},
    {2, 0, 3, 1, 1, {-0x1.75d2dcp-3, 0x1.24efd8p-6, -0x1.095318p-2, 0x1.1545ep-4}},
    {2, 0, 3, 1, 2, {-0x1.1a8fap-2, -0x1.800924p-5, -0x1.2a2538p-2, 0x1.27588ap-4}},
    {2, 0, 3, 1, 3, {-0x1.4add04p-3, 0x1.30f278p-6, -0x1.03b5bp-2, 0x1.2a03ep-4}},
    {3, 0, 4, 1, 0, {-0x1.761248p-3, -0x1.43c0f6p-2, 0x1.b683a6p-3, 0x1.7ff27cp-4}},
    {3, 0, 4, 1, 1, {0x1.a3f078p-3, -0x1.d4c5fcp-3, 0x1.995d4p-4, 0x1.d09cdcp-3}},
    {3, 0, 4, 1, 2, {-0x1.835992p-3, -0x1.8569eep-2, 0x1.bb6842p-3, 0x1.85e9fap-4}},
    {3, 0, 4, 1, 3, {-0x1.576a4ap-3, -0x1.b7795p-2, 0x1.9898ccp-3, 0x1.4c9ae8p-4}},
    {4, 0, 5, 1, 0, {0x1.84a31cp-4, 0x1.68b8aap-3, 0x1.076ce4p-3, -0x1.fd9e4ap-6}},
    {4, 0, 5, 1, 1, {-0x1.b47a44p-5, 0x1.617f6cp-5, 0x1.34e6acp-4, -0x1.0b86a8p-4}},
    {4, 0, 5, 1, 2, {-0x1.60e3f8p-6, 0x1.4db124p-5, 0x1.189a34p-4, -0x1.61e6f4p-5}},
    {4, 0, 5, 1, 3, {-0x1.30063cp-2, 0x1.2f38eep-3, -0x1.0e92bp-3, -0x1.c09fb6p-3}},
    {5, 0, 6, 1, 0, {0x1.c4c1c2p-3, 0x1.8353cp-4, -0x1.043ab2p-2, -0x1.31e7a2p-2}},
    {5, 0, 6, 1, 1, {0x1.0fb65cp-3, -0x1.a72e6cp-3, 0x1.c3dbcp-9, 0x1.f84032p-5}},
    {5, 0, 6, 1, 2, {0x1.5547b6p-2, 0x1.0b6f74p-4, -0x1.40b5c2p-2, -0x1.4bf56cp-2}},
    {5, 0, 6, 1, 3, {0x1.7cbd1ap-4, -0x1.872dbep-5, 0x1.119efcp-3, -0x1.39d9ep-5}},
    {6, 0, 7, 1, 0, {-0x1.d37132p-6, -0x1.6b500ap-4, -0x1.155828p-3, 0x1.8955eap-4}},
    {6, 0, 7, 1, 1, {0x1.aaf5c4p-5, 0x1.6f5902p-5, -0x1.a92748p-3, 0x1.1f2c8ep-3}},
    {6, 0, 7, 1, 2, {-0x1.07525p-5, -0x1.d370ep-4, -0x1.d48248p-4, 0x1.81f33ap-5}},
    {6, 0, 7, 1, 3, {0x1.76b938p-5, 0x1.211762p-5, -0x1.9fff1cp-3, 0x1.1973eap-3}},
    {7, 0, 8, 1, 0, {0x1.045fb8p-9, -0x1.36cd9p-4, 0x1.21544ep-3, 0x1.502d14p-4}},
    {7, 0, 8, 1, 1, {0x1.c474e8p-5, -0x1.e56dfp-5, 0x1.320274p-3, 0x1.24a61p-5}},
    {7, 0, 8, 1, 2, {0x1.f7f224p-4, 0x1.b89c7p-3, 0x1.313682p-7, 0x1.1be64ap-2}},
    {7, 0, 8, 1, 3, {0x1.fbe818p-4, 0x1.cb3c76p-3, 0x1.39c0f2p-6, 0x1.1d1f06p-2}},
    {8, 1, 1, 1, 0, {-0x1.0f4p-3, 0x1.d64p-3, -0x1.2d4p-2, 0x1.47p-5}},
    {8, 1, 1, 1, 1, {-0x1.0f4p-3, 0x1.d64p-3, -0x1.2d4p-2, 0x1.47p-5}},
    {8, 1, 1, 1, 2, {-0x1.0f4p-3, 0x1.d64p-3, -0x1.2d4p-2, 0x1.47p-5}},
    {8, 1, 1, 1, 3, {-0x1.0f4p-3, 0x1.d64p-3, -0x1.2d4p-2, 0x1.47p-5}},
    {9, 1, 1, 2, 0, {-0x1.182b08p-2, -0x1.67568ep-4, -0x1.1b5308p-3, 0x1.6ad99ep-4}},
    {9, 1, 1, 2, 1, {-0x1.3e5932p-2, -0x1.c8a3cp-5, -0x1.4f44e8p-3, 0x1.6e5d0ap-4}},
    {9, 1, 1, 2, 2, {-0x1.29a3f4p-2, -0x1.2b617p-4, -0x1.33188p-3, 0x1.6c7538p-4}},
    {9, 1, 1, 2, 3, {-0x1.b186dp-4, -0x1.da6adap-3, -0x1.8cdaap-6, 0x1.5b0ac8p-4}},
    {10, 1, 1, 3, 0, {0x1.40614ep-2, -0x1.316e64p-3, -0x1.3ee5e2p-2, 0x1.58bb8cp-3}},
    {10, 1, 1, 3, 1, {0x1.21890cp-2, -0x1.6f51acp-3, -0x1.10a8a8p-2, 0x1.25b4c4p-3}},
    {10, 1, 1, 3, 2, {0x1.1435e2p-2, -0x1.e840c6p-3, -0x1.1247bcp-3, 0x1.1b5556p-4}},
    {10, 1, 1, 3, 3, {0x1.201a7cp-2, -0x1.01571ep-2, -0x1.75223p-4, 0x1.6fc294p-5}},
    {11, 1, 1, 4, 0, {0x1.114d2cp-3, -0x1.2efe4cp-4, -0x1.194314p-2, -0x1.f88686p-6}},
    {11, 1, 1, 4, 1, {0x1.84ed12p-3, 0x1.1c234ap-2, -0x1.9f412p-2, -0x1.bcff1ap-5}},
    {11, 1, 1, 4, 2, {0x1.2c944p-3, 0x1.8800ap-5, -0x1.57ae84p-2, 0x1.6e7cecp-5}},
    {11, 1, 1, 4, 3, {0x1.0fedaep-3, -0x1.457188p-4, -0x1.12d19cp-2, -0x1.5d3f5cp-5}},
    {12, 1, 1, 5, 0, {-0x1.304d1cp-5, 0x1.828c0ep-2, -0x1.b81c14p-6, 0x1.90f06cp-4}},
    {12, 1, 1, 5, 1, {-0x1.e68f52p-4, 0x1.4e4d2cp-4, -0x1.2ef2ep-4, 0x1.5f186ep-3}},
    {12, 1, 1, 5, 2, {-0x1.41eff2p-5, 0x1.739232p-2, -0x1.49209p-6, 0x1.637044p-4}},
    {12, 1, 1, 5, 3, {-0x1.400ad8p-2, 0x1.a55c5p-5, -0x1.2cb4p-11, 0x1.285f04p-2}},
    {13, 1, 2, 1, 0, {-0x1.34515ap-3, -0x1.7da342p-5, -0x1.975048p-7, 0x1.d925acp-4}},
    {13, 1, 2, 1, 1, {-0x1.2ef30ep-3, -0x1.686e98p-4, -0x1.1961e8p-6, 0x1.51532ep-4}},
    {13, 1, 2, 1, 2, {-0x1.3275e8p-3, -0x1.f2fe4ep-5, -0x1.cd1798p-7, 0x1.aa28cap-4}},
    {13, 1, 2, 1, 3, {-0x1.376888p-3, -0x1.74b01p-6, -0x1.3dd1dap-7, 0x1.13ab98p-3}},
    {14, 1, 2, 2, 0, {-0x1.4c7a24p-4, 0x1.ed99d4p-3, -0x1.1de1a6p-4, -0x1.b24b04p-3}},
    {14, 1, 2, 2, 1, {-0x1.6dc1e8p-3, 0x1.4e329ep-2, 0x1.a8429cp-3, 0x1.9ca67ep-4}},
    {14, 1, 2, 2, 2, {-0x1.0a7446p-3, 0x1.eb522cp-5, -0x1.4f8d8ep-4, 0x1.bcdd58p-4}},
    {14, 1, 2, 2, 3, {-0x1.34935p-3, 0x1.937fdep-2, 0x1.81637ap-3, 0x1.3cf1p-4}},
    {15, 1, 2, 3, 0, {-0x1.bd5c74p-4, 0x1.30b9d8p-5, 0x1.df6b7cp-7, -0x1.b8290ap-4}},
    {15, 1, 2, 3, 1, {-0x1.545654p-3, 0x1.d67b28p-4, -0x1.6d6302p-4, 0x1.7c5f28p-5}},
    {15, 1, 2, 3, 2, {0x1.febc9cp-4, -0x1.f6a472p-4, 0x1.185aaap-2, -0x1.c86426p-4}},
    {15, 1, 2, 3, 3, {-0x1.f907ccp-3, 0x1.3c6e7cp-3, -0x1.94306p-3, -0x1.48d66p-3}},
    {16, 1, 2, 4, 0, {0x1.ee18ap-5, 0x1.25732ap-4, 0x1.a841p-4, -0x1.1a18p-4}},
    {16, 1, 2, 4, 1, {0x1.17c868p-3, 0x1.380324p-6, 0x1.3ad624p-3, -0x1.89b242p-3}},
    {16, 1, 2, 4, 2, {-0x1.216d54p-3, -0x1.b1b2d2p-6, 0x1.a2d654p-4, -0x1.40aef6p-4}},
    {16, 1, 2, 4, 3, {-0x1.5b903ap-4, 0x1.05f544p-3, 0x1.5627bcp-5, -0x1.3f9968p-5}},
    {17, 1, 2, 5, 0, {0x1.4026c2p-3, -0x1.374b2cp-5, 0x1.39e9bp-3, -0x1.dc4ed8p-3}},
    {17, 1, 2, 5, 1, {0x1.7012b8p-10, -0x1.71bf14p-4, -0x1.785022p-5, -0x1.8eeceap-5}},
    {17, 1, 2, 5, 2, {0x1.2ad67p-5, -0x1.8200e2p-4, 0x1.b182f4p-5, -0x1.b2d8ap-4}},
    {17, 1, 2, 5, 3, {-0x1.dca17cp-5, 0x1.478f44p-4, -0x1.5da57p-5, -0x1.a26f82p-3}},
    {18, 1, 3, 1, 0, {0x1.f9330ep-3, 0x1.04bc2ap-2, 0x1.8ad53cp-3, -0x1.c4ec4p-4}},
    {18, 1, 3, 1, 1, {0x1.b96242p-3, 0x1.2ed15p-2, 0x1.152ee2p-2, 0x1.2664f4p-6}},
    {18, 1, 3, 1, 2, {0x1.eeafb2p-3, 0x1.17023cp-2, 0x1.bbf9fap-3, -0x1.2bc4acp-4}},
    {18, 1, 3, 1, 3, {0x1.155086p-4, 0x1.7b6c2cp-5, 0x1.89e71ap-3, -0x1.75806ep-6}},
    {19, 1, 3, 2, 0, {0x1.ffb074p-6, 0x1.4551b4p-3, -0x1.cdd548p-3, -0x1.3c7ae4p-5}},
    {19, 1, 3, 2, 1, {0x1.d33f04p-8, -0x1.35a84p-6, -0x1.5471ecp-3, 0x1.8adc2p-9}},
    {19, 1, 3, 2, 2, {-0x1.54f8a6p-5, 0x1.ed871ep-4, -0x1.df1166p-4, -0x1.5c18d4p-4}},
    {19, 1, 3, 2, 3, {-0x1.90107p-6, -0x1.19cap-3, -0x1.0ab28cp-2, -0x1.9ddc74p-5}},
    {20, 1, 3, 3, 0, {0x1.a179ep-5, -0x1.b4a6ap-5, -0x1.580d0ap-3, 0x1.57807cp-7}},
    {20, 1, 3, 3, 1, {0x1.2c48bp-4, -0x1.2f0308p-5, -0x1.4e5504p-3, 0x1.52935p-5}},
    {20, 1, 3, 3, 2, {0x1.e7dea8p-3, 0x1.ea5018p-4, -0x1.c1d832p-4, 0x1.3e597cp-6}},
    {20, 1, 3, 3, 3, {0x1.49e568p-4, -0x1.2d1e7ep-3, -0x1.c28562p-3, 0x1.c2733p-6}},
    {21, 1, 3, 4, 0, {-0x1.177616p-4, 0x1.e4362p-5, 0x1.6d0bcp-3, 0x1.6ea9f6p-6}},
    {21, 1, 3, 4, 1, {0x1.41cb44p-6, 0x1.853474p-6, 0x1.e6afcp-3, -0x1.10f736p-6}},
    {21, 1, 3, 4, 2, {-0x1.b8dff4p-5, -0x1.be74cp-6, 0x1.a1923p-3, -0x1.2b04b2p-5}},
    {21, 1, 3, 4, 3, {-0x1.2426f6p-4, -0x1.9ff148p-5, 0x1.ab815ap-3, -0x1.84a8fep-5}},
    {22, 1, 3, 5, 0, {-0x1.f7811p-7, 0x1.2eb12p-3, 0x1.6bb748p-4, 0x1.e766aap-3}},
    {22, 1, 3, 5, 1, {-0x1.27b978p-5, 0x1.04402ap-4, 0x1.624b18p-4, 0x1.cb7ebcp-3}},
    {22, 1, 3, 5, 2, {0x1.7e6748p-5, 0x1.3cb316p-3, 0x1.8f607ep-4, 0x1.1875fep-2}},
    {22, 1, 3, 5, 3, {-0x1.3698b8p-6, 0x1.40aee8p-5, -0x1.385964p-2, 0x1.431a48p-3}},
    {23, 1, 4, 1, 0, {0x1.922ddp-6, -0x1.b13d34p-3, -0x1.53724ap-4, -0x1.466366p-7}},
    {23, 1, 4, 1, 1, {0x1.1c6648p-2, -0x1.651d4cp-3, 0x1.3a6784p-2, -0x1.786d24p-2}},
    {23, 1, 4, 1, 2, {-0x1.679092p-3, -0x1.7e4ef2p-3, -0x1.0dc4fep-3, 0x1.d6e7bcp-3}},
    {23, 1, 4, 1, 3, {0x1.19b1a6p-2, -0x1.a30a5cp-3, 0x1.2c3fc6p-2, -0x1.6b2488p-2}},
    {24, 1, 4, 2, 0, {0x1.9d867cp-6, 0x1.8253e8p-4, 0x1.80aec2p-6, -0x1.6d2c46p-5}},
    {24, 1, 4, 2, 1, {-0x1.64df5cp-3, 0x1.a0741ep-7, 0x1.a45e06p-3, 0x1.7dc2c6p-4}},
    {24, 1, 4, 2, 2, {-0x1.25aaa4p-4, 0x1.8fe0c6p-3, 0x1.8153a2p-5, 0x1.295e38p-5}},
    {24, 1, 4, 2, 3, {0x1.f3c52p-11, -0x1.b53448p-3, -0x1.134088p-5, -0x1.351d8ep-2}},
    {25, 1, 4, 3, 0, {-0x1.19a51cp-3, -0x1.dc2836p-3, -0x1.3892c4p-3, 0x1.50b15ep-3}},
    {25, 1, 4, 3, 1, {-0x1.3cea4cp-5, 0x1.0513cp-10, -0x1.1729c2p-2, -0x1.1dc7d8p-5}},
    {25, 1, 4, 3, 2, {-0x1.f8b7fap-4, -0x1.16b944p-4, -0x1.119968p-2, 0x1.cc2f2ap-5}},
    {25, 1, 4, 3, 3, {-0x1.9bd8cep-4, -0x1.707454p-3, -0x1.1a946p-3, 0x1.080ddp-7}},
    {26, 1, 4, 4, 0, {-0x1.d763cap-4, -0x1.12ef32p-6, -0x1.0f086cp-3, -0x1.3f9776p-3}},
    {26, 1, 4, 4, 1, {-0x1.3c2468p-7, -0x1.af3e12p-6, 0x1.e49c0ep-5, -0x1.4a6e3p-5}},
    {26, 1, 4, 4, 2, {-0x1.05f54p-7, -0x1.b6d584p-7, 0x1.282864p-3, -0x1.2d94a8p-7}},
    {26, 1, 4, 4, 3, {-0x1.3c8b64p-4, -0x1.0dc508p-5, -0x1.2c516cp-5, -0x1.3601aep-5}},
    {27, 1, 4, 5, 0, {-0x1.62ee3p-3, -0x1.3edaf4p-8, -0x1.08997ap-5, 0x1.63a37p-4}},
    {27, 1, 4, 5, 1, {-0x1.8c6488p-4, -0x1.241afap-7, -0x1.821d9ap-4, -0x1.0efe52p-4}},
    {27, 1, 4, 5, 2, {-0x1.151bp-9, -0x1.af4588p-5, -0x1.8b6e58p-6, -0x1.e67e86p-5}},
    {27, 1, 4, 5, 3, {-0x1.6579d2p-3, -0x1.07bdd4p-6, -0x1.16568cp-6, 0x1.e7c3eap-4}},
    {28, 1, 5, 1, 0, {-0x1.1970dep-2, -0x1.1638fcp-3, -0x1.203006p-4, 0x1.235e76p-2}},
    {28, 1, 5, 1, 1, {0x1.834aecp-3, 0x1.9c58a8p-5, 0x1.0f1c08p-2, 0x1.f38864p-3}},
    {28, 1, 5, 1, 2, {0x1.4a0d9p-3, -0x1.3a864p-8, 0x1.c8b144p-3, 0x1.eb158p-3}},
    {28, 1, 5, 1, 3, {0x1.bf48dcp-3, 0x1.622fdp-3, 0x1.49cca8p-2, 0x1.f682d2p-3}},
    {29, 1, 5, 2, 0, {0x1.04d524p-4, -0x1.0c1f4cp-3, 0x1.01de56p-3, -0x1.59f0c8p-3}},
    {29, 1, 5, 2, 1, {-0x1.0acfa8p-3, -0x1.774844p-3, -0x1.17601p-5, 0x1.953f78p-5}},
    {29, 1, 5, 2, 2, {-0x1.844672p-3, 0x1.a3f44ep-5, -0x1.88ce7cp-4, -0x1.37de98p-3}},
    {29, 1, 5, 2, 3, {-0x1.bef1dp-3, -0x1.2f068ap-4, 0x1.6f8068p-4, -0x1.01a96ep-2}},
    {30, 1, 5, 3, 0, {-0x1.97334cp-4, 0x1.17f178p-6, -0x1.2791acp-4, -0x1.1af65p-6}},
    {30, 1, 5, 3, 1, {-0x1.ab8168p-6, -0x1.0dc2f8p-6, -0x1.d4ef5cp-5, 0x1.fc2622p-4}},
    {30, 1, 5, 3, 2, {-0x1.5af9p-3, -0x1.05f3f8p-5, -0x1.c89b5ep-5, 0x1.e6189ap-3}},
    {30, 1, 5, 3, 3, {-0x1.a8087p-6, -0x1.4782d8p-5, -0x1.375018p-4, 0x1.4aae2ep-4}},
    {31, 1, 5, 4, 0, {0x1.a24af6p-4, -0x1.2418cp-4, -0x1.85522p-4, 0x1.b1223cp-6}},
    {31, 1, 5, 4, 1, {0x1.8c0fc8p-3, -0x1.f46b2p-4, -0x1.5b4874p-3, 0x1.9daddap-3}},
    {31, 1, 5, 4, 2, {0x1.2eebe6p-8, -0x1.ae6576p-5, 0x1.325534p-4, -0x1.a5412cp-8}},
    {31, 1, 5, 4, 3, {0x1.9d9c6ep-3, -0x1.eb41c6p-4, 0x1.a8ec84p-4, -0x1.4934d6p-4}},
    {32, 1, 5, 5, 0, {-0x1.22adaep-4, -0x1.210e64p-3, 0x1.127436p-6, -0x1.14af32p-7}},
    {32, 1, 5, 5, 1, {-0x1.4b170cp-3, -0x1.e1fed4p-5, 0x1.82d47ap-3, -0x1.92ec08p-5}},
    {32, 1, 5, 5, 2, {0x1.9701dp-4, -0x1.87d7cp-4, 0x1.4b62bp-3, -0x1.c09134p-5}},
    {32, 1, 5, 5, 3, {0x1.cc165ep-7, -0x1.912e84p-5, 0x1.ad7f16p-4, 0x1.9fe91p-5}},
    {33, 2, 2, 2, 0, {0x1.320682p-1, 0x1.417d3p-2, -0x1.79b1fap-1, 0x0p+0}},
    {33, 2, 2, 2, 1, {0x1.45dfc8p-1, 0x1.cf7a3cp-3, -0x1.798622p-1, 0x0p+0}},
    {33, 2, 2, 2, 2, {-0x1.dba692p-2, -0x1.eb20c8p-3, 0x1.b478c8p-1, 0x0p+0}},
    {33, 2, 2, 2, 3, {-0x1.83e8dp-2, -0x1.b29d2cp-2, 0x1.a512ecp-1, 0x0p+0}},
    {34, 2, 2, 3, 0, {-0x1.9270f4p-1, 0x1.2d439ap-1, -0x1.845462p-3, 0x0p+0}},
    {34, 2, 2, 3, 1, {-0x1.070212p-1, 0x1.2633acp-2, 0x1.9dec38p-1, 0x0p+0}},
    {34, 2, 2, 3, 2, {-0x1.9c113cp-1, -0x1.096298p-2, -0x1.116192p-1, 0x0p+0}},
    {34, 2, 2, 3, 3, {0x1.a1c5dep-2, 0x1.17a9ap-1, 0x1.7690cp-1, 0x0p+0}},
    {35, 2, 2, 4, 0, {-0x1.e7d65ep-1, 0x1.6c4fc4p-5, -0x1.3381fp-2, 0x0p+0}},
    {35, 2, 2, 4, 1, {0x1.17b0aap-4, 0x1.9bf028p-1, 0x1.2e0a78p-1, 0x0p+0}},
    {35, 2, 2, 4, 2, {0x1.623df8p-2, -0x1.df0ee6p-1, -0x1.1db408p-4, 0x0p+0}},
    {35, 2, 2, 4, 3, {-0x1.f9f37ep-1, 0x1.547652p-4, -0x1.07b45ap-3, 0x0p+0}},
    {36, 2, 2, 5, 0, {-0x1.616f3cp-1, -0x1.4ec2f4p-1, 0x1.3d417ep-2, 0x0p+0}},
    {36, 2, 2, 5, 1, {-0x1.dd66cep-4, -0x1.f3aaeap-1, 0x1.79ae28p-3, 0x0p+0}},
    {36, 2, 2, 5, 2, {0x1.b3897p-1, -0x1.eedeacp-2, 0x1.a7d788p-3, 0x0p+0}},
    {36, 2, 2, 5, 3, {0x1.def998p-1, 0x1.1ac064p-2, 0x1.c37bd4p-3, 0x0p+0}},
    {37, 2, 3, 2, 0, {-0x1.883bfcp-1, -0x1.0def8p-3, -0x1.421722p-1, 0x0p+0}},
    {37, 2, 3, 2, 1, {-0x1.66bdcap-1, -0x1.da5964p-3, -0x1.5985b8p-1, 0x0p+0}},
    {37, 2, 3, 2, 2, {-0x1.4f1eecp-1, 0x1.08e888p-1, 0x1.1a3e7p-1, 0x0p+0}},
    {37, 2, 3, 2, 3, {-0x1.09d8f4p-2, -0x1.bed5b8p-3, -0x1.e1a8fap-1, 0x0p+0}},
    {38, 2, 3, 3, 0, {-0x1.aca61p-4, -0x1.82583ep-1, 0x1.4badcap-1, 0x0p+0}},
    {38, 2, 3, 3, 1, {-0x1.b5eba6p-2, -0x1.3eae3cp-1, -0x1.4f9f98p-1, 0x0p+0}},
    {38, 2, 3, 3, 2, {-0x1.32878cp-3, -0x1.8a5844p-2, -0x1.d2418p-1, 0x0p+0}},
    {38, 2, 3, 3, 3, {-0x1.365924p-4, -0x1.89fef2p-1, 0x1.44a9d4p-1, 0x0p+0}},
    {39, 2, 3, 4, 0, {-0x1.64d6bp-2, -0x1.72a97ep-1, 0x1.30d3fap-1, 0x0p+0}},
    {39, 2, 3, 4, 1, {0x1.f9d942p-2, -0x1.bbd674p-1, -0x1.12f7b2p-4, 0x0p+0}},
    {39, 2, 3, 4, 2, {0x1.1cd89p-6, -0x1.ad07dap-1, 0x1.1747bcp-1, 0x0p+0}},
    {39, 2, 3, 4, 3, {-0x1.819cc8p-1, -0x1.22cc72p-1, 0x1.53e6bap-2, 0x0p+0}},
    {40, 2, 3, 5, 0, {-0x1.542fbep-1, -0x1.af349ap-3, 0x1.6f2552p-1, 0x0p+0}},
    {40, 2, 3, 5, 1, {0x1.d66fc8p-1, 0x1.93de76p-2, -0x1.de0f06p-7, 0x0p+0}},
    {40, 2, 3, 5, 2, {-0x1.104a8ap-1, -0x1.4ab7e4p-2, 0x1.90d24cp-1, 0x0p+0}},
    {40, 2, 3, 5, 3, {-0x1.0b6b52p-1, -0x1.a76b12p-1, 0x1.aa1b72p-3, 0x0p+0}},
    {41, 2, 4, 2, 0, {-0x1.fa7e96p-1, -0x1.5a52d8p-4, 0x1.e8cdbep-4, 0x0p+0}},
    {41, 2, 4, 2, 1, {0x1.704836p-4, 0x1.44b7dep-6, -0x1.fdd346p-1, 0x0p+0}},
    {41, 2, 4, 2, 2, {-0x1.2c76bap-1, 0x1.69f158p-2, 0x1.74fb24p-1, 0x0p+0}},
    {41, 2, 4, 2, 3, {0x1.87c488p-4, 0x1.31c2d4p-1, 0x1.97bebcp-1, 0x0p+0}},
    {42, 2, 4, 3, 0, {-0x1.e2c2e8p-2, -0x1.4dc566p-2, -0x1.a38ebcp-1, 0x0p+0}},
    {42, 2, 4, 3, 1, {-0x1.6c467ep-4, 0x1.87af4ap-1, 0x1.46942cp-1, 0x0p+0}},
    {42, 2, 4, 3, 2, {0x1.883dbep-1, 0x1.673d26p-4, -0x1.45ff62p-1, 0x0p+0}},
    {42, 2, 4, 3, 3, {-0x1.02b01ap-3, 0x1.d9572p-1, 0x1.704bccp-2, 0x0p+0}},
    {43, 2, 4, 4, 0, {-0x1.0776ap-4, -0x1.62e6fcp-1, -0x1.6f909p-1, 0x0p+0}},
    {43, 2, 4, 4, 1, {-0x1.634abep-1, -0x1.fa2c08p-2, -0x1.0c10c4p-1, 0x0p+0}},
    {43, 2, 4, 4, 2, {-0x1.d41718p-1, -0x1.131408p-2, 0x1.369a56p-2, 0x0p+0}},
    {43, 2, 4, 4, 3, {-0x1.7ca49cp-2, 0x1.a7413ap-1, 0x1.b08f68p-2, 0x0p+0}},
    {44, 2, 4, 5, 0, {-0x1.4452a8p-2, -0x1.427458p-1, 0x1.6b23e4p-1, 0x0p+0}},
    {44, 2, 4, 5, 1, {0x1.ba9a1cp-1, 0x1.e423a6p-5, 0x1.ff33bp-2, 0x0p+0}},
    {44, 2, 4, 5, 2, {0x1.30e522p-1, -0x1.9111b6p-1, 0x1.6cff84p-3, 0x0p+0}},
    {44, 2, 4, 5, 3, {0x1.98a852p-1, -0x1.d231c4p-4, 0x1.2ee5ep-1, 0x0p+0}},
    {45, 2, 5, 2, 0, {-0x1.590bep-1, -0x1.651ea6p-1, -0x1.f2d6b2p-3, 0x0p+0}},
    {45, 2, 5, 2, 1, {0x1.3c1952p-6, 0x1.e3c15ep-1, 0x1.4ed39p-2, 0x0p+0}},
    {45, 2, 5, 2, 2, {-0x1.f3ef8p-2, -0x1.a237b6p-1, -0x1.3aab48p-2, 0x0p+0}},
    {45, 2, 5, 2, 3, {-0x1.f82808p-2, -0x1.bc9416p-1, -0x1.ed4c32p-5, 0x0p+0}},
    {46, 2, 5, 3, 0, {0x1.82f6eep-1, 0x1.2c290cp-4, -0x1.4d289ap-1, 0x0p+0}},
    {46, 2, 5, 3, 1, {-0x1.59c814p-1, -0x1.bad2fcp-3, -0x1.6900cep-1, 0x0p+0}},
    {46, 2, 5, 3, 2, {0x1.5bc7e8p-3, -0x1.dd0a1p-3, -0x1.ea4456p-1, 0x0p+0}},
    {46, 2, 5, 3, 3, {0x1.889472p-3, -0x1.7ff83ep-2, -0x1.d0628cp-1, 0x0p+0}},
    {47, 2, 5, 4, 0, {-0x1.ab58b8p-1, 0x1.156876p-1, -0x1.95103ep-4, 0x0p+0}},
    {47, 2, 5, 4, 1, {-0x1.7a1b7ap-4, -0x1.d49c7ep-1, -0x1.9190bp-2, 0x0p+0}},
    {47, 2, 5, 4, 2, {0x1.e684f8p-2, 0x1.98d61ep-1, 0x1.7a8816p-2, 0x0p+0}},
    {47, 2, 5, 4, 3, {0x1.487d86p-2, -0x1.928cdap-1, -0x1.0e689ep-1, 0x0p+0}},
    {48, 2, 5, 5, 0, {-0x1.38e0cp-1, 0x1.2ec4fap-1, 0x1.0d691ep-1, 0x0p+0}},
    {48, 2, 5, 5, 1, {-0x1.6d9d2ep-1, 0x1.5929c2p-1, 0x1.826d0ap-3, 0x0p+0}},
    {48, 2, 5, 5, 2, {-0x1.da4f48p-2, 0x1.1a0b5ep-4, -0x1.c46464p-1, 0x0p+0}},
    {48, 2, 5, 5, 3, {-0x1.097c1ep-1, 0x1.8068dep-1, 0x1.a300fcp-2, 0x0p+0}},
    {49, 3, 2, 2, 0, {0x1.a1be02p-3, 0x1.dafep-3, -0x1.40fb1ep-2, 0x1p+0}},
    {49, 3, 2, 2, 1, {0x1.4412ccp-2, 0x1.7b68eep-3, -0x1.f1d8d8p-3, 0x1p+0}},
    {49, 3, 2, 2, 2, {0x1.99872ep-3, -0x1.4d15dcp-3, -0x1.547118p-6, 0x1p+0}},
    {49, 3, 2, 2, 3, {0x1.1037f4p-3, 0x1.0b8f64p-2, -0x1.6cce5ep-2, 0x1p+0}},
    {50, 3, 2, 3, 0, {0x1.9e8682p-4, 0x1.e83e5p-5, 0x1.86ce3ap-3, 0x1p+0}},
    {50, 3, 2, 3, 1, {0x1.4f20cep-3, 0x1.333aap-3, 0x1.235662p-2, 0x1p+0}},
    {50, 3, 2, 3, 2, {0x1.c492a8p-4, 0x1.a58972p-6, 0x1.48c354p-3, 0x1p+0}},
    {50, 3, 2, 3, 3, {0x1.5ded9cp-3, 0x1.6c7978p-3, 0x1.251398p-2, 0x1p+0}},
    {51, 3, 2, 4, 0, {-0x1.3a9d0ap-4, 0x1.015e4p-8, -0x1.1727p-3, 0x1p+0}},
    {51, 3, 2, 4, 1, {-0x1.909d9ep-4, -0x1.17b054p-4, -0x1.3d30ep-4, 0x1p+0}},
    {51, 3, 2, 4, 2, {-0x1.069dcep-2, 0x1.e1a9dcp-4, 0x1.939bbep-3, 0x1p+0}},
    {51, 3, 2, 4, 3, {-0x1.0fb16cp-3, -0x1.a87ed6p-4, -0x1.29239cp-3, 0x1p+0}},
    {52, 3, 2, 5, 0, {-0x1.1659ccp-3, 0x1.2fdefep-2, 0x1.a03d7p-4, 0x1p+0}},
    {52, 3, 2, 5, 1, {-0x1.eeffp-4, 0x1.6ad7a4p-3, 0x1.f7a2dp-4, 0x1p+0}},
    {52, 3, 2, 5, 2, {-0x1.b32982p-4, 0x1.048d0ap-4, 0x1.a77e1ep-4, 0x1p+0}},
    {52, 3, 2, 5, 3, {-0x1.a06a88p-3, 0x1.9c480ep-3, 0x1.1fd246p-4, 0x1p+0}},
    {53, 3, 3, 2, 0, {-0x1.78c048p-3, 0x1.026e08p-2, 0x1.0802ap-3, 0x1p+0}},
    {53, 3, 3, 2, 1, {-0x1.61c258p-2, 0x1.8714f4p-3, 0x1.4770f4p-3, 0x1p+0}},
    {53, 3, 3, 2, 2, {-0x1.092278p-7, 0x1.06f472p-2, 0x1.56de52p-5, 0x1p+0}},
    {53, 3, 3, 2, 3, {-0x1.1d1fdcp-2, 0x1.3e586ap-2, 0x1.08d7b2p-4, 0x1p+0}},
    {54, 3, 3, 3, 0, {0x1.c02bc8p-4, -0x1.fc25ccp-4, 0x1.0faf0cp-5, 0x1p+0}},
    {54, 3, 3, 3, 1, {0x1.631586p-2, -0x1.195758p-2, -0x1.2599cp-5, 0x1p+0}},
    {54, 3, 3, 3, 2, {0x1.0de69p-3, -0x1.848ceap-3, -0x1.2f21ap-5, 0x1p+0}},
    {54, 3, 3, 3, 3, {0x1.68d0eap-3, -0x1.699784p-5, -0x1.807e58p-3, 0x1p+0}},
    {55, 3, 3, 4, 0, {0x1.a0373p-9, -0x1.167a6cp-3, -0x1.bde976p-3, 0x1p+0}},
    {55, 3, 3, 4, 1, {0x1.dcfc36p-4, -0x1.a5129cp-4, -0x1.84bd6p-4, 0x1p+0}},
    {55, 3, 3, 4, 2, {0x1.2c9dp-10, -0x1.2f60d6p-3, -0x1.cbf6bcp-3, 0x1p+0}},
    {55, 3, 3, 4, 3, {0x1.7a7bcp-2, -0x1.2b499ap-3, -0x1.6131cap-2, 0x1p+0}},
    {56, 3, 3, 5, 0, {0x1.f42cbp-6, -0x1.1fc552p-5, -0x1.606d02p-3, 0x1p+0}},
    {56, 3, 3, 5, 1, {0x1.da11b6p-7, 0x1.331d1p-5, -0x1.4796d4p-4, 0x1p+0}},
    {56, 3, 3, 5, 2, {-0x1.2bfb2ep-3, 0x1.0fc2b6p-5, 0x1.b8a28p-3, 0x1p+0}},
    {56, 3, 3, 5, 3, {0x1.ab2174p-5, 0x1.6f597p-4, -0x1.744502p-4, 0x1p+0}},
    {57, 3, 4, 2, 0, {-0x1.5f02fp-3, -0x1.ee338ep-3, 0x1.ffd6fap-3, 0x1p+0}},
    {57, 3, 4, 2, 1, {-0x1.5a242ap-3, -0x1.c723eap-4, 0x1.3f1218p-3, 0x1p+0}},
    {57, 3, 4, 2, 2, {-0x1.f303e2p-3, 0x1.9a4ebcp-3, 0x1.0e0e3ep-2, 0x1p+0}},
    {57, 3, 4, 2, 3, {-0x1.7c0ccp-3, -0x1.15857ap-3, 0x1.4c7356p-2, 0x1p+0}},
    {58, 3, 4, 3, 0, {-0x1.0425f8p-2, 0x1.7dc4ep-2, -0x1.5acb4p-3, 0x1p+0}},
    {58, 3, 4, 3, 1, {0x1.20a532p-3, 0x1.f01ebcp-4, 0x1.2d7506p-3, 0x1p+0}},
    {58, 3, 4, 3, 2, {-0x1.fada98p-3, 0x1.d3b414p-5, -0x1.4d33d4p-3, 0x1p+0}},
    {58, 3, 4, 3, 3, {0x1.415482p-5, 0x1.da180cp-6, 0x1.7c9128p-4, 0x1p+0}},
    {59, 3, 4, 4, 0, {-0x1.7be8fap-5, 0x1.e6057cp-5, -0x1.824bdep-5, 0x1p+0}},
    {59, 3, 4, 4, 1, {-0x1.ba5c88p-8, 0x1.0a858cp-5, 0x1.2c06p-3, 0x1p+0}},
    {59, 3, 4, 4, 2, {0x1.f92294p-6, 0x1.aa7a12p-4, -0x1.153fbp-7, 0x1p+0}},
    {59, 3, 4, 4, 3, {-0x1.500b6cp-3, -0x1.64f1a8p-7, 0x1.5a4f2p-6, 0x1p+0}},
    {60, 3, 4, 5, 0, {0x1.bfe856p-4, -0x1.f9c7fap-3, -0x1.395c4p-3, 0x1p+0}},
    {60, 3, 4, 5, 1, {0x1.7af8a8p-4, -0x1.6526fap-5, 0x1.6c0d8p-10, 0x1p+0}},
    {60, 3, 4, 5, 2, {0x1.9d8966p-8, -0x1.11da8cp-5, -0x1.37b32p-4, 0x1p+0}},
    {60, 3, 4, 5, 3, {0x1.27aabcp-8, -0x1.93d4e4p-5, -0x1.cd24f4p-4, 0x1p+0}},
    {61, 3, 5, 2, 0, {0x1.3503eap-3, -0x1.194f1cp-2, 0x1.d155b2p-5, 0x1p+0}},
    {61, 3, 5, 2, 1, {0x1.ee9ab4p-4, -0x1.04e6b2p-2, 0x1.01c558p-4, 0x1p+0}},
    {61, 3, 5, 2, 2, {0x1.380eecp-3, -0x1.03da7ep-2, 0x1.bdbc1p-5, 0x1p+0}},
    {61, 3, 5, 2, 3, {-0x1.2c4f36p-5, -0x1.2406c2p-4, -0x1.19a74ep-3, 0x1p+0}},
    {62, 3, 5, 3, 0, {0x1.0bd8bcp-3, 0x1.f1f3dp-7, -0x1.0dc426p-7, 0x1p+0}},
    {62, 3, 5, 3, 1, {0x1.700296p-3, -0x1.8e43dap-5, 0x1.53e0eep-7, 0x1p+0}},
    {62, 3, 5, 3, 2, {0x1.3f96ccp-3, 0x1.5272cp-8, -0x1.02654cp-6, 0x1p+0}},
    {62, 3, 5, 3, 3, {-0x1.70334ep-3, -0x1.46bd96p-3, 0x1.96c578p-4, 0x1p+0}},
    {63, 3, 5, 4, 0, {-0x1.a82646p-5, -0x1.04857ep-4, 0x1.e371b8p-3, 0x1p+0}},
    {63, 3, 5, 4, 1, {-0x1.66618p-6, -0x1.7001e8p-5, 0x1.46b5bcp-4, 0x1p+0}},
    {63, 3, 5, 4, 2, {-0x1.5e6b3p-4, -0x1.ee7254p-5, 0x1.227626p-2, 0x1p+0}},
    {63, 3, 5, 4, 3, {0x1.56d978p-4, 0x1.eedb8p-6, 0x1.1b5f88p-5, 0x1p+0}},
    {64, 3, 5, 5, 0, {0x1.d94056p-6, -0x1.6b1082p-3, 0x1.573934p-5, 0x1p+0}},
    {64, 3, 5, 5, 1, {0x1.748b52p-4, 0x1.7f4512p-7, 0x1.f6b4dcp-6, 0x1p+0}},
    {64, 3, 5, 5, 2, {0x1.466fbcp-4, -0x1.4fe628p-7, 0x1.3c49ap-5, 0x1p+0}},
    {64, 3, 5, 5, 3, {0x1.0934a6p-2, 0x1.243a4cp-2, -0x1.975974p-3, 0x1p+0}},
    {65, 4, 2, 2, 0, {0x1.714ef8p-1, -0x1.d91d2ap-2, -0x1.08307ep-1, 0x0p+0}},
    {65, 4, 2, 2, 1, {0x1.ca54e4p-1, -0x1.ad9118p-2, -0x1.34656cp-3, 0x0p+0}},
    {65, 4, 2, 2, 2, {-0x1.1b016cp-3, -0x1.9b6f9ep-1, -0x1.2868dcp-1, 0x0p+0}},
    {65, 4, 2, 2, 3, {-0x1.0a2802p-2, -0x1.e3f60cp-1, -0x1.944b1ap-3, 0x0p+0}},
    {66, 4, 2, 3, 0, {-0x1.fdaf3p-1, -0x1.423f8ap-4, 0x1.b438e2p-5, 0x0p+0}},
    {66, 4, 2, 3, 1, {-0x1.9abf9ep-1, -0x1.4079cp-3, -0x1.26f9c4p-1, 0x0p+0}},
    {66, 4, 2, 3, 2, {-0x1.e47532p-1, 0x1.4186c4p-2, -0x1.3ffc28p-4, 0x0p+0}},
    {66, 4, 2, 3, 3, {-0x1.ac3442p-1, -0x1.2e90bap-2, -0x1.d8dbcp-2, 0x0p+0}},
    {67, 4, 2, 4, 0, {-0x1.818bd8p-1, 0x1.cc2da2p-6, -0x1.509676p-1, 0x0p+0}},
    {67, 4, 2, 4, 1, {-0x1.d02246p-1, -0x1.65f4b8p-4, -0x1.a6f33ap-2, 0x0p+0}},
    {67, 4, 2, 4, 2, {-0x1.d081bcp-1, -0x1.728e74p-4, -0x1.a4a0cp-2, 0x0p+0}},
    {67, 4, 2, 4, 3, {-0x1.4e62b2p-2, 0x1.e3a2e8p-1, -0x1.0ed098p-5, 0x0p+0}},
    {68, 4, 2, 5, 0, {0x1.2da2c6p-3, -0x1.e63938p-1, 0x1.1b27b4p-2, 0x0p+0}},
    {68, 4, 2, 5, 1, {0x1.bdf6fp-1, -0x1.dc9512p-2, -0x1.41ea82p-3, 0x0p+0}},
    {68, 4, 2, 5, 2, {0x1.854628p-1, -0x1.42d84cp-1, -0x1.3f858ep-3, 0x0p+0}},
    {68, 4, 2, 5, 3, {0x1.d67702p-2, -0x1.aa4578p-1, -0x1.3cep-2, 0x0p+0}},
    {69, 4, 3, 2, 0, {0x1.45ac4ep-2, -0x1.519c7ap-1, 0x1.5cc776p-1, 0x0p+0}},
    {69, 4, 3, 2, 1, {-0x1.4d7242p-1, -0x1.51c6ap-1, 0x1.800162p-2, 0x0p+0}},
    {69, 4, 3, 2, 2, {0x1.de73ap-1, -0x1.07a452p-4, -0x1.66903ap-2, 0x0p+0}},
    {69, 4, 3, 2, 3, {-0x1.cfabd2p-2, -0x1.78ca14p-1, 0x1.01bb88p-1, 0x0p+0}},
    {70, 4, 3, 3, 0, {0x1.c1be48p-2, 0x1.2e25b4p-1, -0x1.5ad1cap-1, 0x0p+0}},
    {70, 4, 3, 3, 1, {-0x1.391fd4p-3, 0x1.f231b2p-1, -0x1.61b166p-3, 0x0p+0}},
    {70, 4, 3, 3, 2, {-0x1.4d7724p-5, 0x1.f03c76p-1, 0x1.f15754p-3, 0x0p+0}},
    {70, 4, 3, 3, 3, {-0x1.01f94ap-1, 0x1.7e1afcp-4, 0x1.b7ac3ep-1, 0x0p+0}},
    {71, 4, 3, 4, 0, {0x1.eaeba4p-1, -0x1.7c7d2ep-4, 0x1.12cd42p-2, 0x0p+0}},
    {71, 4, 3, 4, 1, {-0x1.cfbd86p-1, 0x1.5ea348p-4, 0x1.a90e0ap-2, 0x0p+0}},
    {71, 4, 3, 4, 2, {-0x1.afbb12p-2, 0x1.8e403p-1, -0x1.dd40a8p-2, 0x0p+0}},
    {71, 4, 3, 4, 3, {-0x1.cb68ccp-1, 0x1.5f6f74p-6, 0x1.c383d4p-2, 0x0p+0}},
    {72, 4, 3, 5, 0, {0x1.93523cp-1, -0x1.175678p-1, 0x1.24e442p-2, 0x0p+0}},
    {72, 4, 3, 5, 1, {-0x1.dc81e2p-1, -0x1.42954cp-2, -0x1.7cf0fp-3, 0x0p+0}},
    {72, 4, 3, 5, 2, {0x1.f33af6p-1, -0x1.0ffd5ep-6, -0x1.c5453ap-3, 0x0p+0}},
    {72, 4, 3, 5, 3, {0x1.44f47p-1, 0x1.e2d35p-2, -0x1.397a4cp-1, 0x0p+0}},
    {73, 4, 4, 2, 0, {0x1.5fedd2p-2, 0x1.e12558p-4, -0x1.dd0934p-1, 0x0p+0}},
    {73, 4, 4, 2, 1, {-0x1.d5a934p-4, 0x1.b50d28p-2, -0x1.cb495p-1, 0x0p+0}},
    {73, 4, 4, 2, 2, {0x1.39394ap-1, 0x1.6e6768p-2, -0x1.69357ep-1, 0x0p+0}},
    {73, 4, 4, 2, 3, {0x1.a9054p-7, 0x1.c9b07ep-2, -0x1.c9f68p-1, 0x0p+0}},
    {74, 4, 4, 3, 0, {-0x1.f32cbep-1, 0x1.a75af8p-4, 0x1.935904p-3, 0x0p+0}},
    {74, 4, 4, 3, 1, {0x1.14c8ep-2, -0x1.965304p-1, -0x1.171772p-1, 0x0p+0}},
    {74, 4, 4, 3, 2, {0x1.246a8ep-1, -0x1.6575dap-4, 0x1.a1e658p-1, 0x0p+0}},
    {74, 4, 4, 3, 3, {0x1.30f218p-2, -0x1.109ce2p-2, 0x1.d56102p-1, 0x0p+0}},
    {75, 4, 4, 4, 0, {0x1.0fbe66p-2, 0x1.113412p-1, 0x1.9b25eap-1, 0x0p+0}},
    {75, 4, 4, 4, 1, {0x1.e9d38ep-1, 0x1.6106aep-3, 0x1.e06a42p-3, 0x0p+0}},
    {75, 4, 4, 4, 2, {0x1.2b2ff4p-3, 0x1.e4d16ep-1, -0x1.25436p-2, 0x0p+0}},
    {75, 4, 4, 4, 3, {0x1.189c1p-2, 0x1.057fb4p-1, 0x1.a139aap-1, 0x0p+0}},
    {76, 4, 4, 5, 0, {-0x1.77eb82p-2, 0x1.355344p-2, -0x1.c2702ap-1, 0x0p+0}},
    {76, 4, 4, 5, 1, {-0x1.325118p-1, 0x1.6c9762p-2, -0x1.6f8912p-1, 0x0p+0}},
    {76, 4, 4, 5, 2, {-0x1.b55954p-2, 0x1.09c18cp-4, -0x1.cdc276p-1, 0x0p+0}},
    {76, 4, 4, 5, 3, {0x1.6d301ap-2, 0x1.20b99cp-2, 0x1.c8078cp-1, 0x0p+0}},
    {77, 4, 5, 2, 0, {-0x1.68575p-2, 0x1.b0737cp-1, -0x1.9d20aap-2, 0x0p+0}},
    {77, 4, 5, 2, 1, {-0x1.f1681ep-2, 0x1.56eb7cp-2, -0x1.9d6418p-1, 0x0p+0}},
    {77, 4, 5, 2, 2, {-0x1.5f748ap-2, 0x1.83c5c6p-1, -0x1.1c6c36p-1, 0x0p+0}},
    {77, 4, 5, 2, 3, {0x1.359e1ap-1, -0x1.9873ep-4, -0x1.94910ep-1, 0x0p+0}},
    {78, 4, 5, 3, 0, {-0x1.2a931ap-3, -0x1.f98142p-1, -0x1.01a22ap-4, 0x0p+0}},
    {78, 4, 5, 3, 1, {0x1.3bca74p-1, -0x1.7c91cp-1, 0x1.093ba6p-2, 0x0p+0}},
    {78, 4, 5, 3, 2, {-0x1.f2aap-4, 0x1.eb6e4p-1, 0x1.02e0ecp-2, 0x0p+0}},
    {78, 4, 5, 3, 3, {0x1.143852p-1, -0x1.2f9728p-1, -0x1.321224p-1, 0x0p+0}},
    {79, 4, 5, 4, 0, {0x1.1b8866p-1, -0x1.9861bap-1, -0x1.e987fep-3, 0x0p+0}},
    {79, 4, 5, 4, 1, {0x1.7c9efep-2, -0x1.87656ap-2, -0x1.b1292p-1, 0x0p+0}},
    {79, 4, 5, 4, 2, {0x1.26b7e2p-1, -0x1.4ca66ap-2, -0x1.803708p-1, 0x0p+0}},
    {79, 4, 5, 4, 3, {0x1.f9878ap-1, 0x1.31ed76p-3, -0x1.b1a0a4p-5, 0x0p+0}},
    {80, 4, 5, 5, 0, {-0x1.bd10c2p-1, -0x1.d09092p-2, 0x1.921b56p-3, 0x0p+0}},
    {80, 4, 5, 5, 1, {-0x1.0d29aep-1, -0x1.b16aaep-1, 0x1.57a848p-4, 0x0p+0}},
    {80, 4, 5, 5, 2, {0x1.b874f8p-5, -0x1.73e668p-1, 0x1.5ed298p-1, 0x0p+0}},
    {80, 4, 5, 5, 3, {0x1.9797fep-1, 0x1.2df386p-1, -0x1.162ff8p-3, 0x0p+0}},
    {81, 5, 2, 2, 0, {-0x1.129936p-2, -0x1.9cc92cp-4, -0x1.650c5cp-4, 0x1.0cf1e4p+0}},
    {81, 5, 2, 2, 1, {-0x1.222878p-2, -0x1.ddf372p-4, -0x1.f410ccp-5, 0x1.180cbcp+0}},
    {81, 5, 2, 2, 2, {-0x1.394514p-2, 0x1.a8f0aap-3, -0x1.c323eap-4, 0x1.e9646cp-1}},
    {81, 5, 2, 2, 3, {-0x1.219ee8p-2, -0x1.19b5eap-4, -0x1.e6dbc8p-5, 0x1.13f80ap+0}},
    {82, 5, 2, 3, 0, {-0x1.f225d8p-5, -0x1.a048bcp-4, 0x1.33c772p-4, 0x1.dadde8p-1}},
    {82, 5, 2, 3, 1, {-0x1.098aap-2, -0x1.9dca78p-7, 0x1.6bdfacp-6, 0x1.f15d9cp-1}},
    {82, 5, 2, 3, 2, {-0x1.612f8p-3, -0x1.a3e6f4p-4, 0x1.7df176p-5, 0x1.c7ac04p-1}},
    {82, 5, 2, 3, 3, {-0x1.77db6cp-5, 0x1.439dd4p-3, 0x1.62e2fep-7, 0x1.24c29ap+0}},
    {83, 5, 2, 4, 0, {0x1.5ec55ap-2, -0x1.7930b6p-3, -0x1.c652f8p-3, 0x1.3938ccp+0}},
    {83, 5, 2, 4, 1, {0x1.145e28p-3, -0x1.a8d1b4p-6, 0x1.7084cp-3, 0x1.13c32ep+0}},
    {83, 5, 2, 4, 2, {0x1.2af9dcp-3, 0x1.3da7aap-4, 0x1.47780ep-3, 0x1.3f86dcp+0}},
    {83, 5, 2, 4, 3, {0x1.eec1d2p-3, -0x1.1f2ffep-4, -0x1.f0752cp-3, 0x1.39864ep+0}},
    {84, 5, 2, 5, 0, {0x1.d79e8cp-6, -0x1.ef5588p-4, 0x1.4adfap-3, 0x1.20614cp+0}},
    {84, 5, 2, 5, 1, {0x1.252836p-3, -0x1.b621p-4, 0x1.7d006cp-4, 0x1.1391fcp+0}},
    {84, 5, 2, 5, 2, {0x1.68e768p-3, 0x1.92a142p-7, 0x1.8cb51p-3, 0x1.052e18p+0}},
    {84, 5, 2, 5, 3, {0x1.967538p-6, -0x1.07ff5ap-3, 0x1.391d52p-3, 0x1.16f5bap+0}},
    {85, 5, 3, 2, 0, {-0x1.6aed5cp-5, -0x1.990cfcp-4, -0x1.9fc538p-7, 0x1.d8a6a8p-1}},
    {85, 5, 3, 2, 1, {-0x1.44f08p-6, -0x1.60babep-3, -0x1.6a309p-8, 0x1.a69dp-1}},
    {85, 5, 3, 2, 2, {0x1.f921a8p-3, 0x1.69f32ep-5, 0x1.c88a9ap-3, 0x1.3f0924p-1}},
    {85, 5, 3, 2, 3, {0x1.64a8fap-3, -0x1.c7cdccp-4, 0x1.17aa32p-3, 0x1.5e73ep-1}},
    {86, 5, 3, 3, 0, {0x1.42fc34p-9, 0x1.6b374ap-3, -0x1.acf39ap-4, 0x1.30b298p+0}},
    {86, 5, 3, 3, 1, {0x1.14dc32p-6, 0x1.3caf1ap-2, -0x1.7d9a5ap-4, 0x1.16a554p+0}},
    {86, 5, 3, 3, 2, {-0x1.f621dep-5, 0x1.a8215cp-6, -0x1.2ac3e4p-3, 0x1.1d746ap+0}},
    {86, 5, 3, 3, 3, {-0x1.3a2b74p-5, 0x1.15269cp-4, -0x1.5a9df4p-4, 0x1.136528p+0}},
    {87, 5, 3, 4, 0, {-0x1.265e0ep-2, -0x1.49e29ap-4, -0x1.2caea8p-2, 0x1.a292eap-1}},
    {87, 5, 3, 4, 1, {-0x1.5fb0fcp-3, 0x1.a854aap-4, -0x1.8e347ep-5, 0x1.d6a8c8p-1}},
    {87, 5, 3, 4, 2, {-0x1.5bb254p-5, 0x1.89f9f4p-3, 0x1.715c82p-5, 0x1.fc85p-1}},
    {87, 5, 3, 4, 3, {0x1.0cba6ep-11, 0x1.c35ca4p-4, -0x1.f526e8p-4, 0x1.dc6cep-1}},
    {88, 5, 3, 5, 0, {-0x1.08081cp-4, 0x1.007398p-2, -0x1.28748ap-2, 0x1.1ea6c8p+0}},
    {88, 5, 3, 5, 1, {0x1.4f1158p-2, 0x1.b2ab34p-4, 0x1.f2891p-5, 0x1.fee8f4p-1}},
    {88, 5, 3, 5, 2, {0x1.45d464p-4, 0x1.09801ep-4, -0x1.2f722ap-3, 0x1.238a46p+0}},
    {88, 5, 3, 5, 3, {0x1.22c752p-3, 0x1.a2bf54p-5, 0x1.fa27b6p-6, 0x1.ee16ep-1}},
    {89, 5, 4, 2, 0, {-0x1.f449e8p-3, 0x1.147ad8p-6, -0x1.8c392ep-4, 0x1.198818p+0}},
    {89, 5, 4, 2, 1, {-0x1.7691dep-4, 0x1.abc04ap-4, 0x1.12271p-2, 0x1.d4f272p-1}},
    {89, 5, 4, 2, 2, {0x1.e18d44p-3, 0x1.136d44p-6, 0x1.07dca4p-4, 0x1.e59c3ap-1}},
    {89, 5, 4, 2, 3, {-0x1.35ef16p-3, 0x1.0865dp-4, 0x1.18b6e4p-5, 0x1.0817e4p+0}},
    {90, 5, 4, 3, 0, {0x1.b319ecp-5, -0x1.3c8aep-3, -0x1.2059e8p-6, 0x1.c688cp-1}},
    {90, 5, 4, 3, 1, {0x1.88dc46p-2, 0x1.1b21b4p-2, -0x1.721ab8p-5, 0x1.d38528p-1}},
    {90, 5, 4, 3, 2, {0x1.908628p-7, -0x1.42067p-3, 0x1.852e2ep-4, 0x1.ee83c6p-1}},
    {90, 5, 4, 3, 3, {0x1.038a96p-3, 0x1.d04cc4p-8, -0x1.83cce4p-4, 0x1.bddd82p-1}},
    {91, 5, 4, 4, 0, {0x1.0a1a7p-9, -0x1.498a06p-3, -0x1.580666p-5, 0x1.2f81dap+0}},
    {91, 5, 4, 4, 1, {-0x1.7712a8p-6, -0x1.a70a74p-3, -0x1.2a4a88p-3, 0x1.0c2cb8p+0}},
    {91, 5, 4, 4, 2, {0x1.a272cep-3, -0x1.b0a7ccp-4, -0x1.37a088p-3, 0x1.063b12p+0}},
    {91, 5, 4, 4, 3, {0x1.32cc5ap-3, -0x1.f41284p-4, -0x1.110bp-3, 0x1.053134p+0}},
    {92, 5, 4, 5, 0, {-0x1.7596aep-5, 0x1.e23afap-5, -0x1.22b3cp-5, 0x1.15dac6p+0}},
    {92, 5, 4, 5, 1, {0x1.14d9cp-4, 0x1.48402ep-4, -0x1.1719cap-4, 0x1.decd3p-1}},
    {92, 5, 4, 5, 2, {-0x1.2cbf36p-3, 0x1.c9eb36p-3, 0x1.f0ea7cp-7, 0x1.22ce64p+0}},
    {92, 5, 4, 5, 3, {0x1.57f08p-3, 0x1.c79fa4p-5, 0x1.0b62e2p-3, 0x1.08b31p+0}},
    {93, 5, 5, 2, 0, {-0x1.aa5d4p-5, -0x1.ad3a94p-4, -0x1.5c966p-4, 0x1.f1d08ep-1}},
    {93, 5, 5, 2, 1, {0x1.f62262p-5, 0x1.eec8e4p-5, -0x1.f358dcp-3, 0x1.c854d4p-1}},
    {93, 5, 5, 2, 2, {-0x1.77d298p-5, -0x1.e1c974p-4, -0x1.3c780cp-4, 0x1.f390cp-1}},
    {93, 5, 5, 2, 3, {0x1.4cf2ccp-3, 0x1.ad36d4p-4, -0x1.125ebcp-2, 0x1.bcf47p-1}},
    {94, 5, 5, 3, 0, {-0x1.457d38p-3, 0x1.eca4ccp-4, -0x1.ab0076p-5, 0x1.be40dcp-1}},
    {94, 5, 5, 3, 1, {-0x1.1e2094p-3, -0x1.69c3a4p-6, -0x1.6d940ap-6, 0x1.210518p+0}},
    {94, 5, 5, 3, 2, {-0x1.55aeeep-3, 0x1.70abf8p-8, 0x1.079d0ap-5, 0x1.14bbp+0}},
    {94, 5, 5, 3, 3, {-0x1.4737bp-3, -0x1.6bdcdep-3, -0x1.19c4a6p-3, 0x1.bf29bep-1}},
    {95, 5, 5, 4, 0, {0x1.279028p-4, 0x1.df3fap-4, -0x1.58c1aap-3, 0x1.b82fdep-1}},
    {95, 5, 5, 4, 1, {-0x1.14d3cp-6, 0x1.fc3e48p-8, 0x1.08f62p-7, 0x1.0b51bcp+0}},
    {95, 5, 5, 4, 2, {0x1.64247ep-6, -0x1.1ef3ccp-6, 0x1.ef2474p-4, 0x1.0f6facp+0}},
    {95, 5, 5, 4, 3, {-0x1.cd9e34p-5, 0x1.2f698ep-4, -0x1.1b6614p-3, 0x1.010944p+0}},
    {96, 5, 5, 5, 0, {-0x1.da9522p-4, -0x1.fb8112p-6, -0x1.9ad0b4p-3, 0x1.2b4d48p+0}},
    {96, 5, 5, 5, 1, {-0x1.df07a4p-4, 0x1.5ce724p-3, -0x1.4388aap-4, 0x1.c25a7ep-1}},
    {96, 5, 5, 5, 2, {0x1.eaf124p-6, -0x1.63ef18p-4, 0x1.730896p-4, 0x1.ed89p-1}},
    {96, 5, 5, 5, 3, {0x1.9dff94p-4, 0x1.006d0ep-5, -0x1.3afeeep-3, 0x1.e697c8p-1}},
};

TEST(Bezier, MatchesReferenceBits) {
  int checked = 0;
  for (const Golden& g : kGolden) {
    Rng r{uint32_t(1000 + g.caseNo)};
    const int dim = (g.kind == 2 || g.kind == 3) ? 3 : 4;
    float cp[25 * 4];
    for (int i = 0; i < g.uorder * g.vorder * dim; ++i) cp[i] = r.next();
    if (g.kind >= 4)
      for (int i = 0; i < g.uorder * g.vorder; ++i) cp[i * 4 + 3] = 1.0f + r.next();
    const float u1 = r.next(), u2 = u1 + 0.75f, v1 = r.next(), v2 = v1 - 0.5f;
    float us[4], vs[4];
    for (int i = 0; i < 4; ++i) {
      us[i] = u1 + 0.75f * (0.5f + 0.5f * r.next() * 1.9f);
      vs[i] = v1 - 0.5f * (0.5f + 0.5f * r.next() * 1.9f);
    }
    // The reference's parameter mapping: (u - u1) · (1 / (u2 - u1)), in float.
    const float uu = (us[g.sample] - u1) * (1.0f / (u2 - u1)), vv = (vs[g.sample] - v1) * (1.0f / (v2 - v1));
    float out[4] = {0, 0, 0, 1};
    if (g.kind == 0) {
      gl_compat::eval::hornerCurve(cp, 4, 4, g.uorder, uu, out);
    } else if (g.kind == 1) {
      gl_compat::eval::hornerSurface(cp, 4, g.uorder, g.vorder, uu, vv, out);
    } else {
      float p[4] = {0, 0, 0, 1}, du[4], dv[4], n[3];
      gl_compat::eval::casteljauSurface(cp, dim, g.uorder, g.vorder, uu, vv, p, du, dv);
      gl_compat::eval::surfaceNormal(p, du, dv, dim, n);
      if (g.kind == 2 || g.kind == 4) {  // the recording's q is not a normal component
        std::memcpy(out, n, sizeof n);
        out[3] = g.expect[3];
      } else {
        std::memcpy(out, p, sizeof p);
      }
    }
    for (int k = 0; k < 4; ++k)
      EXPECT_EQ(out[k], g.expect[k]) << "case " << g.caseNo << " kind " << g.kind << " orders " << g.uorder << "x"
                                      << g.vorder << " sample " << g.sample << " component " << k;
    ++checked;
  }
  EXPECT_GT(checked, 300);
}

// de Casteljau's point equals Horner's to rounding (they are the same polynomial).
TEST(Bezier, CasteljauAndHornerAgree) {
  Rng r{7};
  for (int uo = 1; uo <= 6; ++uo)
    for (int vo = 1; vo <= 6; ++vo) {
      float cp[36 * 3];
      for (float& x : cp) x = r.next();
      float h[3], c[3], du[3], dv[3];
      gl_compat::eval::hornerSurface(cp, 3, uo, vo, 0.3f, 0.8f, h);
      gl_compat::eval::casteljauSurface(cp, 3, uo, vo, 0.3f, 0.8f, c, du, dv);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(h[k], c[k], 1e-5f) << uo << "x" << vo;
    }
}

// A plane's normal is its unit normal, and a degenerate (order 1) direction gives a zero one.
TEST(Bezier, PlaneNormalAndDegenerateOrder) {
  const float plane[12] = {0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0};  // (i, j) -> (i, j, 0)
  float p[3], du[3], dv[3], n[3];
  gl_compat::eval::casteljauSurface(plane, 3, 2, 2, 0.25f, 0.5f, p, du, dv);
  gl_compat::eval::surfaceNormal(p, du, dv, 3, n);
  EXPECT_EQ(n[0], 0.0f);
  EXPECT_EQ(n[1], 0.0f);
  EXPECT_EQ(n[2], 1.0f);
  const float line[6] = {0, 0, 0, 1, 1, 1};
  gl_compat::eval::casteljauSurface(line, 3, 2, 1, 0.5f, 0.5f, p, du, dv);
  gl_compat::eval::surfaceNormal(p, du, dv, 3, n);
  EXPECT_EQ(n[0], 0.0f);
  EXPECT_EQ(n[1], 0.0f);
  EXPECT_EQ(n[2], 0.0f);
  EXPECT_EQ(p[0], 0.5f);
}

class EvalApi : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(ctx.ok()); }
  // Enables through the evaluator's own capability hook (glEnable reaches it once
  // src/state/api_state.cpp calls evalCapability).
  static void enable(GLenum cap) { *gl_compat::evalCapability(*gl_compat::Context::current(), cap) = GL_TRUE; }
  Context ctx{8, 8};
};

TEST_F(EvalApi, ErrorsInReferenceOrder) {
  const float pts[64] = {};
  glMap1f(GL_MAP1_VERTEX_3, 0, 0, 3, 2, pts);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);  // u1 == u2
  glMap1f(GL_TEXTURE_2D, 0, 0, 3, 2, pts);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);  // before the target
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, pts);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 31, pts);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 2, pts);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);  // stride < 3
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, nullptr);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glMap1f(GL_TEXTURE_2D, 0, 1, 3, 2, pts);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, pts);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 2, 2, pts);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);  // vstride < 3
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 0, 3, 2, pts);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glMapGrid1f(0, 0, 1);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glMapGrid1f(3, 1, 1);
  EXPECT_GL_ERROR(GL_NO_ERROR);  // an empty grid domain is allowed
  glMapGrid2f(2, 0, 1, 0, 0, 1);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glEvalMesh1(GL_FILL, 0, 1);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glEvalMesh2(GL_TRIANGLES, 0, 1, 0, 1);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glBegin(GL_POINTS);
  glEvalMesh1(GL_POINT, 0, 1);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glBegin(GL_POINTS);
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, pts);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glBegin(GL_POINTS);
  glEvalPoint1(1);
  glEvalCoord1f(0.5f);
  glEnd();
  EXPECT_GL_ERROR(GL_NO_ERROR);  // evaluation is allowed inside glBegin/glEnd
  GLfloat v[4];
  glGetMapfv(GL_TEXTURE_2D, GL_ORDER, v);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glGetMapfv(GL_MAP1_VERTEX_3, GL_TEXTURE_2D, v);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glActiveTexture(GL_TEXTURE1);
  glMap1f(GL_MAP1_TEXTURE_COORD_2, 0, 1, 2, 2, pts);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);  // evaluators feed unit 0 only
  glActiveTexture(GL_TEXTURE0);
}

TEST_F(EvalApi, InitialMapsAndQueries) {
  GLfloat v[8];
  glGetMapfv(GL_MAP1_COLOR_4, GL_COEFF, v);
  EXPECT_EQ(v[0], 1.0f);
  EXPECT_EQ(v[3], 1.0f);
  glGetMapfv(GL_MAP2_VERTEX_4, GL_COEFF, v);
  EXPECT_EQ(v[2], 0.0f);
  EXPECT_EQ(v[3], 1.0f);
  glGetMapfv(GL_MAP2_NORMAL, GL_COEFF, v);
  EXPECT_EQ(v[2], 1.0f);
  glGetMapfv(GL_MAP2_INDEX, GL_COEFF, v);
  EXPECT_EQ(v[0], 1.0f);
  GLint iv[8];
  glGetMapiv(GL_MAP2_TEXTURE_COORD_2, GL_ORDER, iv);
  EXPECT_EQ(iv[0], 1);
  EXPECT_EQ(iv[1], 1);
  glGetMapiv(GL_MAP2_TEXTURE_COORD_2, GL_DOMAIN, iv);
  EXPECT_EQ(iv[1], 1);
  EXPECT_EQ(iv[3], 1);
  // glGetMapiv rounds halves away from zero (probed).
  const float p2[6] = {0.6f, 1.5f, -2.5f, 3.49f, 0.5f, -0.5f};
  glMap1f(GL_MAP1_TEXTURE_COORD_2, 0.4f, 2.6f, 2, 3, p2);
  glGetMapiv(GL_MAP1_TEXTURE_COORD_2, GL_COEFF, iv);
  const GLint want[6] = {1, 2, -3, 3, 1, -1};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(iv[i], want[i]) << i;
  glGetMapiv(GL_MAP1_TEXTURE_COORD_2, GL_DOMAIN, iv);
  EXPECT_EQ(iv[0], 0);
  EXPECT_EQ(iv[1], 3);
  // glMap2d converts to float; the strides pick the points, stored u major.
  const double pd[2 * 3 * 2] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  glMap2d(GL_MAP2_TEXTURE_COORD_1, 0, 1, 6, 2, 0, 1, 2, 3, pd);  // u stride 6, v stride 2
  GLdouble dv[6];
  glGetMapdv(GL_MAP2_TEXTURE_COORD_1, GL_COEFF, dv);
  const double wantd[6] = {1, 3, 5, 7, 9, 11};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(dv[i], wantd[i]) << i;
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(EvalApi, EvaluatedValuesDoNotBecomeCurrent) {
  const float tc[8] = {0.25f, 0.5f, 0.75f, 1, 0.5f, 0.25f, 0, 1};
  glMap1f(GL_MAP1_TEXTURE_COORD_4, 0, 1, 4, 2, tc);
  const float col[8] = {1, 0, 0, 1, 0, 1, 0, 1};
  glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, col);
  const float pos[6] = {-1, 0, 0, 1, 0, 0};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, pos);
  enable(GL_MAP1_TEXTURE_COORD_4);
  enable(GL_MAP1_COLOR_4);
  enable(GL_MAP1_VERTEX_3);
  glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
  glTexCoord2f(3, 4);
  glBegin(GL_POINTS);
  glEvalCoord1f(0.5f);
  glEnd();
  glEvalCoord1f(0.25f);  // outside glBegin/glEnd as well
  GLfloat c[4], t[4];
  glGetFloatv(GL_CURRENT_COLOR, c);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
  EXPECT_EQ(c[0], 0.1f);
  EXPECT_EQ(c[3], 0.4f);
  EXPECT_EQ(t[0], 3.0f);
  EXPECT_EQ(t[1], 4.0f);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// A mesh draws: an unlit flat patch covering the viewport fills every pixel.
TEST_F(EvalApi, Mesh2FillCoversTheViewport) {
  const float patch[12] = {-1, -1, 0, -1, 1, 0, 1, -1, 0, 1, 1, 0};
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, patch);
  enable(GL_MAP2_VERTEX_3);
  glMapGrid2f(4, 0, 1, 3, 0, 1);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 1, 1);
  glEvalMesh2(GL_FILL, 0, 4, 0, 3);
  glFinish();
  int lit = 0;
  for (uint32_t px : ctx.read()) lit += gltest::channel(px, 0) == 255;
  EXPECT_EQ(lit, 64);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

}  // namespace
