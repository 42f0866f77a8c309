//! Parsers fed arbitrary and mutated input never panic: they return a value or a typed error.
//! (A stable-toolchain stand-in for fuzzing; the mutations start from valid files.)

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::packing::contacts::{ContactOptions, contact_statistics};
use cohesion::packing::io::{read_lammps_dump, read_packing};
use cohesion::perc::plan::evaluate_scene;
use cohesion::perc::scene::{DEFAULT_SCENE_TOML, Scene};
use proptest::prelude::*;

const DUMP: &str = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp pp ff\n0 4\n0 4\n0 4\n\
                    ITEM: ATOMS id type x y z radius\n1 1 0.5 2 2 0.5\n2 1 1.5 2 2 0.5\n3 2 2.5 2 2 0.5\n";
const PACKING: &str = "# box 0 4 0 4 0 4 periodic\n0.5 2 2 0.5\n1.5 2 2 0.5\n2.5 2 2 0.5\n";

/// Replaces, deletes or inserts bytes at a few positions.
fn mutate(base: &str, edits: &[(usize, u8, u8)]) -> String {
    let mut b = base.as_bytes().to_vec();
    for &(pos, op, byte) in edits {
        if b.is_empty() {
            break;
        }
        let i = pos % b.len();
        match op % 3 {
            0 => b[i] = byte,
            1 => {
                b.remove(i);
            }
            _ => b.insert(i, byte),
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

fn edits() -> impl Strategy<Value = Vec<(usize, u8, u8)>> {
    proptest::collection::vec(
        (
            any::<usize>(),
            any::<u8>(),
            prop_oneof![
                any::<u8>(),
                Just(b'-'),
                Just(b'e'),
                Just(b'9'),
                Just(b'\n'),
                Just(b' '),
                Just(b'.')
            ],
        ),
        1..8,
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1500))]

    #[test]
    fn scene_parser_and_planner_never_panic(e in edits()) {
        let text = mutate(DEFAULT_SCENE_TOML, &e);
        if let Ok(scene) = Scene::from_toml_str(&text)
            && let Ok(r) = evaluate_scene(&scene)
        {
            prop_assert!(r.fc_pa.is_finite());
        }
    }

    #[test]
    fn dump_and_packing_readers_never_panic(e in edits()) {
        for (base, dump) in [(DUMP, true), (PACKING, false)] {
            let text = mutate(base, &e);
            let p = if dump { read_lammps_dump(text.as_bytes()) } else { read_packing(text.as_bytes()) };
            if let Ok(p) = p
                && let Ok(s) = contact_statistics(&p, &ContactOptions::default())
            {
                prop_assert!(s.mean_coordination.is_finite());
            }
        }
    }

    #[test]
    fn arbitrary_text_never_panics(s in ".{0,400}") {
        let _ = Scene::from_toml_str(&s);
        let _ = read_lammps_dump(s.as_bytes());
        let _ = read_packing(s.as_bytes());
    }
}
