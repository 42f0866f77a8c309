use super::*;
use crate::psd::SizeDistribution;

/// A log-normal volume distribution (median 50 µm, σ_g = 1.6) on 60 bins of ratio 1.1 from
/// 5 µm, as (lower, upper, volume per cent) rows.
fn log_normal_bins() -> Vec<(f64, f64, f64)> {
    let (median, ls) = (50.0f64, 1.6f64.ln());
    let cdf = |d: f64| 0.5 * (1.0 + erf((d / median).ln() / (ls * 2f64.sqrt())));
    let mut rows = Vec::new();
    let mut lower = 5.0;
    for _ in 0..60 {
        let upper = lower * 1.1;
        rows.push((lower, upper, 100.0 * (cdf(upper) - cdf(lower))));
        lower = upper;
    }
    // The tails outside the bins go to the end bins, so that the column sums to 100.
    let n = rows.len();
    rows[0].2 += 100.0 * cdf(5.0);
    rows[n - 1].2 += 100.0 * (1.0 - cdf(rows[n - 1].1));
    rows
}

/// erf by Abramowitz–Stegun 7.1.26 (error below 1.5e-7): the test needs a smooth log-normal
/// distribution, not an exact one; its moments are checked to 1 % only.
fn erf(x: f64) -> f64 {
    let t = 1.0 / (1.0 + 0.327_591_1 * x.abs());
    let y = 1.0
        - (((((1.061_405_429 * t - 1.453_152_027) * t) + 1.421_413_741) * t - 0.284_496_736) * t
            + 0.254_829_592)
            * t
            * (-x * x).exp();
    y.copysign(x)
}

fn edges_csv(rows: &[(f64, f64, f64)]) -> String {
    let mut s = String::from("lower_um,upper_um,volume_percent\n");
    for (a, b, p) in rows {
        s.push_str(&format!("{a},{b},{p}\n"));
    }
    s
}

#[test]
fn two_bins_are_the_same_two_classes() {
    let psd = MeasuredPsd::from_csv("diameter_um,mass_percent\n45,30\n130,70\n").unwrap();
    let d = psd.discretise(None).unwrap();
    assert_eq!(d.classes, vec![(45e-6, 0.3), (130e-6, 0.7)]);
    assert_eq!(d.class_edges_m, vec![(45e-6f64 * 130e-6).sqrt()]);
    let from_file = SizeDistribution::from_mass_fractions(&d.classes).unwrap();
    let given = SizeDistribution::from_mass_fractions(&[(45e-6, 0.3), (130e-6, 0.7)]).unwrap();
    assert_eq!(from_file, given);
    // In metres, and listed downwards, the same.
    let metres = MeasuredPsd::from_csv("mass_percent, diameter_m\n70,130e-6\n30,45e-6\n").unwrap();
    assert_eq!(metres.discretise(None).unwrap().classes, d.classes);
}

#[test]
fn a_laser_diffraction_distribution_keeps_its_moments_in_few_classes() {
    let rows = log_normal_bins();
    let psd = MeasuredPsd::from_csv(&edges_csv(&rows)).unwrap();
    assert!(psd.warnings.is_empty(), "{:?}", psd.warnings);
    let d = psd.discretise(None).unwrap();
    let k = d.classes.len();
    assert!(k > 2 && k < 30, "{k} classes");
    assert!(d.classes_moments.largest_deviation(&d.measured) <= 0.01);
    // d32 is kept exactly by the rule; a few classes break the tolerance (d43 low, span wide).
    assert!((d.classes_moments.d32_m / d.measured.d32_m - 1.0).abs() < 1e-12);
    let few = psd.discretise(Some(4)).unwrap();
    assert!(few.classes.len() <= 4);
    assert!(few.classes_moments.largest_deviation(&d.measured) > 0.01);
    // The log-normal's own moments: d43 = median·exp(ln²σ/2), d32 = median·exp(−ln²σ/2).
    let ls2 = 1.6f64.ln().powi(2);
    assert!((d.measured.d43_m / (50e-6 * (0.5 * ls2).exp()) - 1.0).abs() < 0.01);
    assert!((d.measured.d32_m / (50e-6 * (-0.5 * ls2).exp()) - 1.0).abs() < 0.01);
    let mass: f64 = d.classes.iter().map(|c| c.1).sum();
    assert!((mass - 1.0).abs() < 1e-12);
}

#[test]
fn cumulative_and_number_forms_of_one_distribution_agree() {
    let rows = log_normal_bins();
    let differential = MeasuredPsd::from_csv(&edges_csv(&rows)).unwrap();
    let mut cumulative = String::from("lower_um,upper_um,cumulative_volume_percent\n");
    let mut number = String::from("lower_um,upper_um,number_percent\n");
    let mut below = 0.0;
    for (a, b, p) in &rows {
        below += p;
        cumulative.push_str(&format!("{a},{b},{below}\n"));
        number.push_str(&format!("{a},{b},{}\n", p / (a * b).sqrt().powi(3)));
    }
    let cumulative = MeasuredPsd::from_csv(&cumulative).unwrap();
    for (x, y) in differential
        .volume_fractions()
        .iter()
        .zip(cumulative.volume_fractions())
    {
        assert!((x - y).abs() < 1e-12);
    }
    // Number per cents that do not sum to 100 are refused; normalised ones agree.
    assert!(MeasuredPsd::from_csv(&number).is_err());
    let total: f64 = rows
        .iter()
        .map(|(a, b, p)| p / (a * b).sqrt().powi(3))
        .sum();
    let mut scaled = String::from("lower_um,upper_um,number_percent\n");
    for (a, b, p) in &rows {
        scaled.push_str(&format!(
            "{a},{b},{}\n",
            100.0 * p / (a * b).sqrt().powi(3) / total
        ));
    }
    let number = MeasuredPsd::from_csv(&scaled).unwrap();
    for (x, y) in differential
        .volume_fractions()
        .iter()
        .zip(number.volume_fractions())
    {
        assert!((x / y - 1.0).abs() < 1e-9 || *x < 1e-12);
    }
}

#[test]
fn a_cumulative_curve_of_sizes_makes_bins_between_them() {
    let psd =
        MeasuredPsd::from_csv("diameter_um,cumulative_mass_percent\n10,0\n20,25\n40,75\n80,100\n")
            .unwrap();
    assert_eq!(psd.volume_fractions(), &[0.25, 0.5, 0.25]);
    let d = psd.diameters_m();
    assert!((d[0] / (200f64.sqrt() * 1e-6) - 1.0).abs() < 1e-15);
    assert_eq!(psd.edges_m().unwrap()[2], (40e-6, 80e-6));
}

/// The message of a refused file.
fn refused(text: &str) -> String {
    MeasuredPsd::from_csv(text).unwrap_err().to_string()
}

#[test]
fn the_mistakes_users_make_are_named() {
    let cases = [
        (
            "Size (um),Volume (%)\n1,100\n",
            "unknown column 'Size (um)'",
        ),
        (
            "diameter_um,volume_percnt\n1,100\n",
            "unknown column 'volume_percnt'",
        ),
        (
            "diameter_um,diameter_um,volume_percent\n1,1,100\n",
            "appears twice",
        ),
        (
            "diameter_um,volume_percent,mass_percent\n1,50,50\n",
            "two amount columns",
        ),
        ("diameter_um\n1\n", "no amount column"),
        ("volume_percent\n100\n", "no size column"),
        (
            "diameter_um,upper_um,volume_percent\n1,2,100\n",
            "size columns",
        ),
        ("lower_um,upper_m,volume_percent\n1,2,100\n", "size columns"),
        (
            "diameter_um,volume_percent\n10,0.3\n20,0.7\n",
            "fractions, not per cent",
        ),
        (
            "diameter_um,volume_percent\n10,30\n20,50\n",
            "80 %, not 100 %",
        ),
        (
            "diameter_um,volume_percent\n10,-30\n20,130\n",
            "line 2: column 'volume_percent': -30 % is negative",
        ),
        ("diameter_um,volume_percent\n0,30\n20,70\n", "must be > 0"),
        (
            "diameter_um,volume_percent\n10,30\n30,20\n20,50\n",
            "line 4: sizes out of order",
        ),
        (
            "lower_um,upper_um,volume_percent\n1,3,50\n2,4,50\n",
            "overlap",
        ),
        (
            "lower_um,upper_um,volume_percent\n3,1,100\n",
            "not above the lower edge",
        ),
        (
            "diameter_um,cumulative_volume_percent\n1,10\n2,5\n3,100\n",
            "falls from 10 to 5",
        ),
        (
            "diameter_um,cumulative_volume_percent\n1,20\n2,100\n",
            "cut off",
        ),
        (
            "diameter_um,volume_percent\n10,abc\n",
            "line 2: column 'volume_percent': 'abc' is not a number",
        ),
        ("diameter_um,volume_percent\n10,inf\n", "not finite"),
        ("diameter_um,volume_percent\n", "no rows"),
        ("diameter_um,volume_percent\n10,50,3\n", "line 2"),
    ];
    for (text, expected) in cases {
        let message = refused(text);
        assert!(message.contains(expected), "{text:?}: {message}");
    }
    assert!(refused("Size (um),x\n").contains("rename the instrument's export columns"));
}

#[test]
fn near_hundred_is_normalised_with_a_warning_and_zero_classes_refused() {
    let psd = MeasuredPsd::from_csv("diameter_um,volume_percent\n10,30\n20,70.5\n").unwrap();
    assert_eq!(psd.warnings.len(), 1);
    assert!((psd.volume_fractions()[0] - 30.0 / 100.5).abs() < 1e-15);
    assert!(psd.discretise(Some(0)).is_err());
    let below =
        MeasuredPsd::from_csv("diameter_um,cumulative_volume_percent\n1,0.5\n2,100\n").unwrap();
    assert!(below.warnings[0].contains("below the smallest size"));
    assert_eq!(below.volume_fractions(), &[1.0]);
}
