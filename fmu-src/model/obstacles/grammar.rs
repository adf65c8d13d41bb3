//! The `obstacles` string: `"x,y,z,r; x,y,z,r; ..."`, read with located errors and written at full precision.

use super::{check_count, check_extent, ObstacleError, Sphere};

/// Parses `"x,y,z,r; x,y,z,r; ..."` (whitespace allowed, a trailing `;` tolerated, empty for none): finite numbers,
/// `r > 0`, centres and radii within [`MAX_COORDINATE`](super::MAX_COORDINATE) and
/// [`MAX_RADIUS`](super::MAX_RADIUS), at most [`MAX_OBSTACLES`](super::MAX_OBSTACLES) spheres.
pub fn parse(text: &str) -> Result<Vec<Sphere>, ObstacleError> {
    if text.trim().is_empty() {
        return Ok(Vec::new());
    }
    let groups: Vec<&str> = text.split(';').collect();
    let mut spheres = Vec::new();
    for (i, group) in groups.iter().enumerate() {
        if group.trim().is_empty() {
            if i + 1 == groups.len() && i > 0 {
                continue;
            }
            return Err(ObstacleError(format!("sphere {} is empty", i + 1)));
        }
        let values: Vec<&str> = group.split(',').map(str::trim).collect();
        if values.len() != 4 {
            return Err(ObstacleError(format!(
                "sphere {} ({:?}) has {} numbers, expected 4 (x,y,z,r)",
                i + 1,
                group.trim(),
                values.len()
            )));
        }
        let mut v = [0.0; 4];
        for (k, text) in values.iter().enumerate() {
            v[k] = text
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    ObstacleError(format!(
                        "sphere {}: {:?} is not a finite number",
                        i + 1,
                        text
                    ))
                })?;
        }
        if v[3] <= 0.0 {
            return Err(ObstacleError(format!(
                "sphere {}: radius {:?} is not positive",
                i + 1,
                v[3]
            )));
        }
        let sphere = Sphere::new(v[0], v[1], v[2], v[3]);
        check_extent(&format!("sphere {}", i + 1), &sphere)?;
        spheres.push(sphere);
    }
    check_count(spheres.len())?;
    Ok(spheres)
}

/// The spheres in the `obstacles` grammar, at full precision (shortest round-trip form).
pub fn format(spheres: &[Sphere]) -> String {
    spheres
        .iter()
        .map(|s| {
            format!(
                "{:?},{:?},{:?},{:?}",
                s.centre.x, s.centre.y, s.centre.z, s.radius
            )
        })
        .collect::<Vec<_>>()
        .join("; ")
}

#[cfg(test)]
mod tests {
    use super::super::MAX_OBSTACLES;
    use super::*;

    #[test]
    fn parse_reports_what_is_wrong_and_where_and_format_round_trips() {
        let cases = [
            ("1,2,3", "sphere 1 (\"1,2,3\") has 3 numbers, expected 4"),
            ("1,2,3,4;;", "sphere 2 is empty"),
            ("1,2,3,4; 1,x,3,4", "sphere 2: \"x\" is not a finite number"),
            ("1,2,3,inf", "sphere 1: \"inf\" is not a finite number"),
            ("1,2,3,0", "sphere 1: radius 0.0 is not positive"),
            ("1,2,3,-2", "sphere 1: radius -2.0 is not positive"),
            (
                "0,0,0,1; 1e160,0,0,1e160",
                "sphere 2: x = 1e160 is too far: a centre coordinate is at most 1e5 m",
            ),
            ("0,-100000.5,0,1", "sphere 1: y = -100000.5 is too far"),
            ("0,0,2e6,1", "sphere 1: z = 2000000.0 is too far"),
            (
                "0,0,0,100001",
                "sphere 1: radius 100001.0 is too large: at most 1e5 m",
            ),
        ];
        for (text, message) in cases {
            let err = parse(text).unwrap_err().0;
            assert!(err.starts_with(message), "{text}: {err}");
        }
        assert_eq!(parse("  ").unwrap(), vec![]);
        assert_eq!(parse("-1e5,1e5,1e5,1e5").unwrap().len(), 1);
        let text = "0.1,-2,3,4.25; 50,1e-3,0,5;";
        let spheres = parse(text).unwrap();
        assert_eq!(spheres.len(), 2);
        assert_eq!(parse(&format(&spheres)).unwrap(), spheres);
        let many = vec!["0,0,0,1"; MAX_OBSTACLES + 1].join(";");
        assert!(parse(&many).unwrap_err().0.contains("at most 256"));
        assert_eq!(
            parse(&vec!["0,0,0,1"; MAX_OBSTACLES].join(";"))
                .unwrap()
                .len(),
            256
        );
    }
}
