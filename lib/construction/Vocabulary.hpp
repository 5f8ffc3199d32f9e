// The observations and placement actions of the construction domain (Sections 5.1.2.3-5.1.2.4),
// as values with their names: <FLUSH X Y>, <CORNER X Y>, <Z RIGHT FLUSH X Y>, <Z LEFT FLUSH X Y>, <Z CORNER X Y>.
#pragma once

#include "mrsc/construction/Grid.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace mrsc::construction {

enum class SiteKind : std::int8_t { Flush, Corner };

// What a robot reads at a site: the kind of pair and its two colours, X on the robot's right and
// Y on its left. <FLUSH R B> and <FLUSH B R> are different observations (Section 5.1.2.3).
struct Observation {
  SiteKind kind = SiteKind::Flush;
  Colour right = Colour::R;  // X
  Colour left = Colour::R;   // Y

  std::string name() const;  // "<FLUSH R B>"
  // The same colours in the same order read as the other kind: the only misreading there is.
  Observation misread() const { return {kind == SiteKind::Flush ? SiteKind::Corner : SiteKind::Flush, right, left}; }
  static std::optional<Observation> parse(std::string_view text, std::string* why = nullptr);

  friend bool operator==(const Observation&, const Observation&) = default;
  friend auto operator<=>(const Observation&, const Observation&) = default;
};

enum class PlacementKind : std::int8_t { RightFlush, LeftFlush, Corner };

// A brick placement relative to the pair the robot sees: <Z RIGHT FLUSH X Y> puts Z in front of X,
// <Z LEFT FLUSH X Y> in front of Y, <Z CORNER X Y> in the nook of the corner X Y.
struct Placement {
  Colour brick = Colour::R;  // Z
  PlacementKind kind = PlacementKind::RightFlush;
  Colour right = Colour::R;  // X
  Colour left = Colour::R;   // Y

  // The observation the placement is relative to: <FLUSH X Y> or <CORNER X Y>.
  Observation trigger() const {
    return {kind == PlacementKind::Corner ? SiteKind::Corner : SiteKind::Flush, right, left};
  }
  std::string name() const;  // "<G RIGHT FLUSH R B>"
  static std::optional<Placement> parse(std::string_view text, std::string* why = nullptr);

  friend bool operator==(const Placement&, const Placement&) = default;
  friend auto operator<=>(const Placement&, const Placement&) = default;
};

}  // namespace mrsc::construction
