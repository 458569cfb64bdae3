//! POV-Ray's language-version rules in one table.
//!
//! A scene's `#version` changes defaults and formulas. POV-Ray decides some of
//! them from the version number as written (3.7 when nothing is written) and
//! others from the *effective* version, which is 3.62 when the scene never
//! sets `#version` at all. Every such decision in rovray asks this table.

/// The language version state of a scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LanguageVersion {
    /// The version in hundredths (`#version 3.7` → 370).
    pub number: u32,
    /// Whether `#version` (or a version option) was ever given.
    pub explicit: bool,
}

impl Default for LanguageVersion {
    fn default() -> Self {
        LanguageVersion {
            number: 370,
            explicit: false,
        }
    }
}

/// Which version number a rule looks at.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Basis {
    /// The number as currently set (3.7 by default).
    Raw,
    /// The number if set explicitly, 3.62 otherwise.
    Effective,
}

/// A behaviour that depends on the language version.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Behaviour {
    /// `;` is mandatory after float, vector and colour declarations.
    DeclareSemicolonRequired,
    /// A colour identifier at the start of a declaration is a numeric expression.
    ColourIdentifierIsExpression,
    /// The default noise generator is 2 (otherwise 1).
    NoiseGenerator2,
    /// Without `assumed_gamma`, a working gamma of 1.0 is implied (otherwise gamma is off).
    ImpliedAssumedGamma,
    /// Surface opacity is `1 − f − t` (otherwise `1 − (f·max(rgb) + t)`).
    ModernOpacity,
    /// Rays that miss composite sky and background as in 3.7.
    ModernSky,
    /// The background colour is premultiplied by `1 − transmit` at parse time.
    PremultipliedBackground,
    /// Macros may be defined.
    Macros,
    /// Camera statements are applied in a fixed order.
    FixedCameraOrder,
}

/// (behaviour, first version it applies to, which number decides).
const RULES: &[(Behaviour, u32, Basis)] = &[
    (Behaviour::DeclareSemicolonRequired, 350, Basis::Raw),
    (Behaviour::ColourIdentifierIsExpression, 350, Basis::Raw),
    (Behaviour::NoiseGenerator2, 350, Basis::Raw),
    (Behaviour::ImpliedAssumedGamma, 370, Basis::Effective),
    (Behaviour::ModernOpacity, 370, Basis::Effective),
    (Behaviour::ModernSky, 370, Basis::Effective),
    (Behaviour::PremultipliedBackground, 370, Basis::Effective),
    (Behaviour::Macros, 310, Basis::Raw),
    (Behaviour::FixedCameraOrder, 350, Basis::Raw),
];

/// The effective version of a scene that never wrote `#version`.
pub const IMPLICIT_EFFECTIVE_VERSION: u32 = 362;

impl LanguageVersion {
    /// The version POV-Ray uses for compatibility switches.
    pub fn effective(self) -> u32 {
        if self.explicit {
            self.number
        } else {
            IMPLICIT_EFFECTIVE_VERSION
        }
    }

    /// Whether `behaviour` applies under this version.
    pub fn has(self, behaviour: Behaviour) -> bool {
        let &(_, since, basis) = RULES
            .iter()
            .find(|(b, _, _)| *b == behaviour)
            .expect("every behaviour has a rule");
        let v = match basis {
            Basis::Raw => self.number,
            Basis::Effective => self.effective(),
        };
        v >= since
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scenes_without_version_are_legacy_for_effective_rules() {
        let v = LanguageVersion::default();
        assert!(!v.has(Behaviour::ModernOpacity));
        assert!(!v.has(Behaviour::ImpliedAssumedGamma));
        assert!(v.has(Behaviour::NoiseGenerator2));
        assert!(v.has(Behaviour::DeclareSemicolonRequired));
    }

    #[test]
    fn explicit_versions_decide_both_bases() {
        let v37 = LanguageVersion {
            number: 370,
            explicit: true,
        };
        assert!(v37.has(Behaviour::ModernOpacity));
        let v36 = LanguageVersion {
            number: 360,
            explicit: true,
        };
        assert!(!v36.has(Behaviour::ModernOpacity));
        assert!(v36.has(Behaviour::DeclareSemicolonRequired));
        let v31 = LanguageVersion {
            number: 310,
            explicit: true,
        };
        assert!(!v31.has(Behaviour::NoiseGenerator2));
    }
}
