// The 18-entry state vector (paper eq. (11) states 1-16 plus the Pade delay states z1, z2).
// Index = state number - 1. Units: positions m, velocities m/s; x3/x4 are
// the swash-plate signal in "metres of actuator command" and its rate; z1 m, z2 m/s.
// Up is positive; absolute positions are measured from the datum configuration (docs/model.md,
// section "Conventions and state vector").
#pragma once

#include <array>
#include <cstddef>

namespace heavelab {

inline constexpr std::size_t kStateSize = 18;
using StateArray = std::array<double, kStateSize>;

enum StateIndex : int {
    kX1HeavePos = 0,   // x1  vessel heave displacement            m
    kX2HeaveVel,       // x2  vessel heave velocity                m/s
    kX3Swash,          // x3  swash-plate signal                   m     (frozen if passive)
    kX4SwashRate,      // x4  rate of x3                           m/s   (frozen if passive)
    kX5ActPos,         // x5  actuator extension rel. to vessel    m     (frozen if passive)
    kX6ActVel,         // x6  actuator extension rate              m/s   (frozen if passive)
    kX7CompPos,        // x7  compensator (crown block), absolute  m
    kX8CompVel,        // x8  compensator velocity                 m/s
    kX9BlockPos,       // x9  travelling block, absolute           m
    kX10BlockVel,      // x10 travelling block velocity            m/s
    kX11UpperPos,      // x11 upper drill-string lump, absolute    m
    kX12UpperVel,      // x12 upper lump velocity                  m/s
    kX13LowerPos,      // x13 lower lump (drilled section + BHA)   m
    kX14LowerVel,      // x14 lower lump velocity                  m/s
    kX15SubPos,        // x15 impedance sub moving part + bit      m     (frozen without sub)
    kX16SubVel,        // x16 sub/bit velocity                     m/s   (frozen without sub)
    kZ1Pade,           // z1  Pade delay state                     m     (frozen if tau_d = 0)
    kZ2Pade,           // z2  Pade delay state rate                m/s   (frozen if tau_d = 0)
};

}  // namespace heavelab
