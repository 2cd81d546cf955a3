//! The figures drawn into SVG: layers, thinning, markers, scales, labels, languages.

#![allow(clippy::unwrap_used)]

use super::flat::tick_label_in;
use super::*;
use crate::i18n::{catalogue, english, Language};
use crate::model::load_builtin;

fn instant(chain: &crate::kinematics::Chain, t: f64) -> Instant {
    let k = chain.evaluate(t).unwrap();
    Instant { t, point: k.end }
}

#[test]
fn tick_labels_are_in_the_readers_format() {
    let chain = load_builtin("rr-paper").unwrap();
    let trajectory = chain.sample(&chain.grid()).unwrap();
    let labels = |svg: &str| -> Vec<String> {
        svg.split("<text")
            .skip(1)
            .filter_map(|t| {
                Some(
                    t.split_once('>')?
                        .1
                        .split_once("</text>")?
                        .0
                        .trim()
                        .to_string(),
                )
            })
            .filter(|t| t.starts_with(|c: char| c == '-' || c.is_ascii_digit()))
            .collect()
    };
    let en = labels(&svg_figure(FigureSet::Fig4, &trajectory, None, english()).unwrap());
    let sk = labels(
        &svg_figure(
            FigureSet::Fig4,
            &trajectory,
            None,
            crate::i18n::catalogue(Language::Slovak),
        )
        .unwrap(),
    );
    assert!(en.iter().any(|t| t.contains('.')), "{en:?}");
    assert_eq!(
        sk,
        en.iter().map(|t| t.replace('.', ",")).collect::<Vec<_>>()
    );
}

#[test]
fn every_figure_of_every_paper_model_draws_into_svg() {
    for name in ["rr-paper", "rtt-paper", "rrtr-basket"] {
        let chain = load_builtin(name).unwrap();
        let trajectory = chain.sample(&chain.grid()).unwrap();
        let at = instant(&chain, 10.0);
        for set in FigureSet::ALL {
            let svg = svg_figure(set, &trajectory, Some(&at), english()).unwrap();
            assert!(svg.starts_with("<svg"), "{name} {set:?}");
            assert!(
                svg.contains("<polyline") || svg.contains("<path"),
                "{name} {set:?}"
            );
            for c in set.charts() {
                assert!(svg.contains(&c.title), "{name} {set:?}: {}", c.title);
            }
            assert!(svg.contains("t [s]") || set == FigureSet::Fig8, "{set:?}");
        }
    }
}

#[test]
fn curves_are_thinned_to_the_pixels_and_markers_sit_inside_the_plot() {
    let chain = load_builtin("rr-paper").unwrap();
    let trajectory = chain.sample(&chain.grid()).unwrap();
    assert_eq!(trajectory.len(), 29_001);
    let at = instant(&chain, 10.0);
    let mut svg = String::new();
    let layout = {
        let root = SVGBackend::with_string(&mut svg, FigureSet::Fig4.size()).into_drawing_area();
        draw_figure(&root, FigureSet::Fig4, &trajectory, Some(&at), english()).unwrap()
    };
    assert_eq!(layout.figure, "fig4");
    assert_eq!(layout.charts.len(), 3);
    for c in &layout.charts {
        let [l, t, r, b] = c.plot;
        assert!(l < r && t < b, "{c:?}");
        let width = usize::try_from(r - l).unwrap();
        if c.kind == "time" {
            assert!(
                c.points <= 2 * width + 2,
                "{}: {} points for {width} columns",
                c.title,
                c.points
            );
        } else {
            assert!(c.points < 29_001 / 5, "{}: {} points", c.title, c.points);
        }
        assert!(c.points > 10, "{}", c.title);
        let [mx, my] = c.marker.unwrap();
        assert!(
            mx >= l && mx < r && my >= t && my < b,
            "{}: marker {mx},{my} outside {:?}",
            c.title,
            c.plot
        );
    }
    // x1M(t): the marker is where t = 10 and x1M(10) map linearly into the plot.
    let c = &layout.charts[1];
    let [l, top, r, b] = c.plot;
    let fx = (10.0 - c.x_range[0]) / (c.x_range[1] - c.x_range[0]);
    let fy = (c.y_range[1] - at.point.r.x) / (c.y_range[1] - c.y_range[0]);
    let expected = [
        f64::from(l) + fx * f64::from(r - l),
        f64::from(top) + fy * f64::from(b - top),
    ];
    let [mx, my] = c.marker.unwrap();
    assert!(
        (f64::from(mx) - expected[0]).abs() <= 2.0,
        "{mx} vs {}",
        expected[0]
    );
    assert!(
        (f64::from(my) - expected[1]).abs() <= 2.0,
        "{my} vs {}",
        expected[1]
    );
}

#[test]
fn the_three_layers_draw_what_the_whole_figure_draws() {
    // Layer by layer (all axes, then all curves, then all markers) the SVG has the
    // same elements as the figure drawn chart by chart, and the same layout.
    for name in ["rr-paper", "rtt-paper"] {
        let chain = load_builtin(name).unwrap();
        let trajectory = chain.sample(&chain.grid()).unwrap();
        let at = instant(&chain, 10.0);
        for set in FigureSet::ALL {
            let whole = svg_figure(set, &trajectory, Some(&at), english()).unwrap();
            let mut layered = String::new();
            let layout = {
                let root = SVGBackend::with_string(&mut layered, set.size()).into_drawing_area();
                root.fill(&WHITE).unwrap();
                let ranges = figure_ranges(set, &trajectory);
                let axes = draw_axes(&root, set, &ranges, english()).unwrap();
                let points = draw_curves(
                    &root,
                    &axes,
                    &trajectory,
                    &Shared::new(),
                    Thinning::PerPixel,
                );
                let markers = draw_markers(&root, &axes, Some(&at)).unwrap();
                axes.layout(&points.unwrap(), &markers)
            };
            let sorted = |svg: &str| {
                let mut lines: Vec<String> = svg.lines().map(str::to_string).collect();
                lines.sort();
                lines
            };
            assert_eq!(sorted(&layered), sorted(&whole), "{name} {set:?}");
            let mut svg = String::new();
            let expected = {
                let root = SVGBackend::with_string(&mut svg, set.size()).into_drawing_area();
                draw_figure(&root, set, &trajectory, Some(&at), english()).unwrap()
            };
            assert_eq!(layout, expected, "{name} {set:?}");
        }
    }
}

#[test]
fn tick_labels_never_read_minus_zero() {
    assert_eq!(tick_label(-1e-17), tick_label(0.0));
    assert!(!tick_label(-1e-17).starts_with('-'));
    assert_eq!(tick_label(-0.5), "-0.5");
    assert_eq!(tick_label_in(-0.5, Language::Slovak), "-0,5");
    assert_eq!(
        tick_label_in(-1e-17, Language::Ukrainian),
        tick_label_in(0.0, Language::Ukrainian)
    );
}

#[test]
fn projections_are_drawn_at_equal_scales() {
    let (x, y) = equal_scales((-1.0, 1.0), (-1.0, 1.0), (400, 200));
    assert_eq!((x, y), ((-2.0, 2.0), (-1.0, 1.0)));
    let (x, y) = equal_scales((0.0, 4.0), (0.0, 1.0), (200, 200));
    assert_eq!((x, y), ((0.0, 4.0), (-1.5, 2.5)));
    // In every figure: a metre is as many pixels across as up, within a pixel.
    let chain = crate::model::load_builtin("rr-paper").unwrap();
    let trajectory = chain.sample(&chain.grid()).unwrap();
    for set in [FigureSet::Fig4, FigureSet::Fig8] {
        let mut svg = String::new();
        let layout = {
            let root = SVGBackend::with_string(&mut svg, set.size()).into_drawing_area();
            draw_figure(&root, set, &trajectory, None, english()).unwrap()
        };
        for c in layout.charts.iter().filter(|c| c.kind == "plane") {
            let [l, t, r, b] = c.plot;
            let across = f64::from(r - l) / (c.x_range[1] - c.x_range[0]);
            let up = f64::from(b - t) / (c.y_range[1] - c.y_range[0]);
            assert!(
                (across / up - 1.0).abs() < 0.01,
                "{}: {across} / {up}",
                c.title
            );
        }
    }
}

#[test]
fn ranges_are_compared_bit_for_bit() {
    let chain = load_builtin("rr-paper").unwrap();
    let trajectory = chain.sample(&chain.grid()).unwrap();
    let a = figure_ranges(FigureSet::Fig11, &trajectory);
    assert_eq!(a.len(), 4);
    assert!(ChartRanges::same(
        &a,
        &figure_ranges(FigureSet::Fig11, &trajectory)
    ));
    let mut b = a.clone();
    b[3].y.0 = f64::from_bits(b[3].y.0.to_bits() + 1);
    assert!(!ChartRanges::same(&a, &b));
    assert!(!ChartRanges::same(&a, &a[..3]));
    let zero = [ChartRanges {
        x: (0.0, 1.0),
        y: (0.0, 1.0),
        z: None,
    }];
    let negative_zero = [ChartRanges {
        x: (-0.0, 1.0),
        ..zero[0]
    }];
    assert!(!ChartRanges::same(&zero, &negative_zero));
}

#[test]
fn an_empty_trajectory_is_an_error_not_a_panic() {
    let empty = Trajectory::default();
    for set in FigureSet::ALL {
        assert_eq!(
            svg_figure(set, &empty, None, english()),
            Err(PlotError::NoSamples)
        );
    }
    let bad = Instant {
        t: f64::NAN,
        point: PointJet::default(),
    };
    let chain = load_builtin("rtt-paper").unwrap();
    let trajectory = chain
        .sample(&crate::kinematics::TimeGrid::single(2.0))
        .unwrap();
    for set in FigureSet::ALL {
        assert!(
            svg_figure(set, &trajectory, Some(&bad), english()).is_ok(),
            "{set:?}"
        );
    }
}

#[test]
fn titles_follow_the_language() {
    use crate::i18n::{catalogue, Language};
    let chain = load_builtin("rr-paper").unwrap();
    let trajectory = chain.sample(&chain.grid()).unwrap();
    let svg = |set, language| svg_figure(set, &trajectory, None, catalogue(language)).unwrap();
    let sk = svg(FigureSet::Fig4, Language::Slovak);
    assert!(sk.contains("Trajektória y1M = y1M(x1M)"));
    assert!(sk.contains("x1M [m]") && sk.contains("t [s]"));
    let uk = svg(FigureSet::Fig11, Language::Ukrainian);
    assert!(uk.contains("Модуль |r1M|(t)"));
    let en = svg_figure(FigureSet::Fig4, &trajectory, None, english()).unwrap();
    assert!(en.contains("Trajectory y1M = y1M(x1M)"));
}

#[test]
fn why_a_figure_cannot_be_drawn_is_told_in_the_readers_language() {
    let all = [
        PlotError::NoSamples,
        PlotError::Drawing("the canvas is gone".into()),
        PlotError::NoContext,
        PlotError::NoOffscreen,
        PlotError::NoCopy,
    ];
    assert_eq!(
        PlotError::Drawing("the canvas is gone".into()).to_string(),
        "the figure cannot be drawn: the canvas is gone"
    );
    assert_eq!(
        PlotError::NoContext.to_string(),
        "the figure cannot be drawn: this browser cannot draw on a canvas"
    );
    assert_eq!(
        PlotError::NoCopy
            .message()
            .render(catalogue(Language::Slovak)),
        "graf nemožno vykresliť: plátno nemožno skopírovať"
    );
    for language in Language::ALL {
        let cat = catalogue(language);
        let texts: Vec<String> = all.iter().map(|e| e.message().render(cat)).collect();
        for (e, text) in all.iter().zip(&texts) {
            assert!(
                !text.is_empty() && !text.contains('{') && !text.contains("figures."),
                "{language:?} {e:?}: {text}"
            );
            if language != Language::English {
                assert_ne!(text, &e.to_string(), "{language:?} {e:?}: in English");
            }
        }
        // Each says something of its own.
        for (k, a) in texts.iter().enumerate() {
            assert!(texts[k + 1..].iter().all(|b| a != b), "{language:?}: {a}");
        }
    }
}
