//! The report of `cohesion contacts` (and of the Python binding's `contacts`): the contact
//! statistics within a gap tolerance ([`ContactStats`]) and the load-bearing backbone of the
//! overlapping contacts ([`BackboneStats`]), one value serialized as one flat record.

use crate::PackingError;
use crate::contacts::{ContactOptions, ContactStats, KeyedPairs, contact_statistics};
use crate::io::Packing;
use crate::mechanics::{BackboneStats, backbone_statistics};

/// A packing's contact report: every contact within the gap tolerance, and the backbone
/// (the spheres that carry load by the options' [`BackboneRule`](crate::mechanics::BackboneRule))
/// by the same classes.
///
/// Serialized as the fields of [`ContactStats`] in their order followed by
/// `backbone_min_contacts` (4 frictionless, 2 frictional), `backbone_coordination`,
/// `backbone_fractions` (per class), `backbone_partial_coordination` and
/// `backbone_contact_fractions` (a map keyed "i-j").
#[derive(Debug, Clone, PartialEq)]
pub struct ContactReport {
    /// The contacts within the gap tolerance.
    pub stats: ContactStats,
    /// The k-core of the overlapping contacts (k = 4 frictionless, 2 frictional).
    pub backbone: BackboneStats,
}

/// The contact report of a packing (see [`ContactReport`]).
///
/// # Errors
/// As [`contact_statistics`] and [`backbone_statistics`]: bad class edges, an overlap beyond
/// `opts.max_overlap`, no counted sphere.
///
/// ```
/// # use cohesion_packing::{io::read_packing, contacts::ContactOptions, contact_report::*};
/// // Simple cubic lattice squeezed by 1 %: six contacts each, all of them load-bearing.
/// let mut text = String::from("# box 0 3.96 0 3.96 0 3.96 periodic\n");
/// for i in 0..4 { for j in 0..4 { for k in 0..4 {
///     text += &format!("{} {} {} 0.5\n", 0.99 * i as f64, 0.99 * j as f64, 0.99 * k as f64);
/// }}}
/// let r = contact_report(&read_packing(text.as_bytes()).unwrap(), &ContactOptions::default()).unwrap();
/// assert_eq!(r.stats.mean_coordination, 6.0);
/// assert_eq!(r.backbone.backbone_fractions, vec![1.0]);
/// ```
pub fn contact_report(p: &Packing, opts: &ContactOptions) -> Result<ContactReport, PackingError> {
    Ok(ContactReport {
        stats: contact_statistics(p, opts)?,
        backbone: backbone_statistics(p, opts.class_edges_m.as_deref(), opts.backbone_rule)?,
    })
}

impl serde::Serialize for ContactReport {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        #[derive(serde::Serialize)]
        struct Backbone<'a> {
            backbone_min_contacts: usize,
            backbone_coordination: f64,
            backbone_fractions: &'a [f64],
            backbone_partial_coordination: &'a [Vec<f64>],
            backbone_contact_fractions: KeyedPairs<'a, f64>,
        }
        #[derive(serde::Serialize)]
        struct Flat<'a> {
            #[serde(flatten)]
            stats: &'a ContactStats,
            #[serde(flatten)]
            backbone: Backbone<'a>,
        }
        let b = &self.backbone;
        Flat {
            stats: &self.stats,
            backbone: Backbone {
                backbone_min_contacts: b.min_contacts,
                backbone_coordination: b.coordination,
                backbone_fractions: &b.backbone_fractions,
                backbone_partial_coordination: &b.partial_coordination,
                backbone_contact_fractions: KeyedPairs(&b.contact_fractions),
            },
        }
        .serialize(s)
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::io::read_packing;

    /// A small sphere touching one sphere of a squeezed lattice within the gap tolerance is a
    /// contact of the statistics but not of the backbone; the record keeps the statistics'
    /// fields first, in order, and appends the backbone's.
    #[test]
    fn a_touching_rattler_is_a_contact_but_not_load_bearing() {
        let mut text = crate::mechanics::backbone::tests::squeezed_lattice();
        let c = (0.5 + 0.1 - 1e-3) / 3f64.sqrt();
        text += &format!("{c} {c} {c} 0.1\n");
        let r = contact_report(
            &read_packing(text.as_bytes()).unwrap(),
            &ContactOptions::default(),
        )
        .unwrap();
        assert_eq!(r.stats.partial_coordination[0][1], 1.0);
        assert_eq!(r.backbone.backbone_fractions, vec![0.0, 1.0]);
        let v = serde_json::to_value(&r).unwrap();
        let keys: Vec<&str> = v.as_object().unwrap().keys().map(|k| k.as_str()).collect();
        let stats = serde_json::to_value(&r.stats).unwrap();
        let stat_keys: Vec<&str> = stats
            .as_object()
            .unwrap()
            .keys()
            .map(|k| k.as_str())
            .collect();
        assert_eq!(keys[..stat_keys.len()], stat_keys[..]);
        assert_eq!(
            keys[stat_keys.len()..],
            [
                "backbone_min_contacts",
                "backbone_coordination",
                "backbone_fractions",
                "backbone_partial_coordination",
                "backbone_contact_fractions"
            ]
        );
        assert_eq!(v["backbone_coordination"], serde_json::json!(6.0));
        assert_eq!(
            v["backbone_contact_fractions"]["1-1"],
            serde_json::json!(1.0)
        );
        assert_eq!(
            v["backbone_contact_fractions"]["0-1"],
            serde_json::json!(0.0)
        );
    }
}
