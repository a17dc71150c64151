//! Space specifications on the command line: `NAME[:key=value,key=value...]`,
//! e.g. `cube:d=3` or `torus:a=2,b=1`.

use super::CliError;

/// A parsed `--space` argument.
#[derive(Clone, Debug, PartialEq)]
pub struct SpaceSpec {
    /// The space's name (`cube`, `torus`, ...).
    pub name: String,
    /// `key=value` pairs in the order given.
    pub params: Vec<(String, String)>,
    /// The text as given (for messages and reports).
    pub text: String,
}

impl std::str::FromStr for SpaceSpec {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        let text = text.trim();
        let (name, rest) = match text.split_once(':') {
            Some((n, r)) => (n, r),
            None => (text, ""),
        };
        if name.is_empty() {
            return Err("expected NAME[:key=value,...], e.g. cube:d=3".into());
        }
        let mut params = Vec::new();
        for kv in rest.split(',').filter(|s| !s.trim().is_empty()) {
            let (k, v) = kv
                .split_once('=')
                .ok_or_else(|| format!("parameter `{kv}` must be key=value"))?;
            let k = k.trim().to_string();
            if params.iter().any(|(q, _): &(String, String)| *q == k) {
                return Err(format!("parameter `{k}` is given twice"));
            }
            params.push((k, v.trim().to_string()));
        }
        Ok(SpaceSpec {
            name: name.trim().to_ascii_lowercase(),
            params,
            text: text.to_string(),
        })
    }
}

impl SpaceSpec {
    /// Fail on parameters outside `allowed`, naming the valid ones.
    pub fn check_keys(&self, allowed: &[&str]) -> Result<(), CliError> {
        for (k, _) in &self.params {
            if !allowed.contains(&k.as_str()) {
                let valid = if allowed.is_empty() {
                    "it takes no parameters".to_string()
                } else {
                    format!("valid parameters: {}", allowed.join(", "))
                };
                return Err(CliError::usage(format!(
                    "--space {}: unknown parameter `{k}` for `{}` ({valid})",
                    self.text, self.name
                )));
            }
        }
        Ok(())
    }

    fn raw(&self, key: &str) -> Option<&str> {
        self.params
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    /// A finite number parameter with a default.
    pub fn f64_or(&self, key: &str, default: f64) -> Result<f64, CliError> {
        match self.raw(key) {
            None => Ok(default),
            Some(v) => match v.parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(x),
                _ => Err(CliError::usage(format!(
                    "--space {}: `{key}` must be a finite number, got `{v}`",
                    self.text
                ))),
            },
        }
    }

    /// An integer parameter with a default, checked against `range`.
    pub fn usize_or(
        &self,
        key: &str,
        default: usize,
        range: std::ops::RangeInclusive<usize>,
    ) -> Result<usize, CliError> {
        let v = match self.raw(key) {
            None => default,
            Some(v) => v.parse::<usize>().map_err(|_| {
                CliError::usage(format!(
                    "--space {}: `{key}` must be an integer, got `{v}`",
                    self.text
                ))
            })?,
        };
        if !range.contains(&v) {
            return Err(CliError::usage(format!(
                "--space {}: `{key}` = {v} is out of range (valid: {} to {})",
                self.text,
                range.start(),
                range.end()
            )));
        }
        Ok(v)
    }
}

/// Parse a comma-separated list of finite numbers for argument `arg`,
/// expecting `d` of them.
pub fn parse_list(arg: &str, text: &str, d: usize) -> Result<Vec<f64>, CliError> {
    let vals: Result<Vec<f64>, _> = text.split(',').map(|t| t.trim().parse::<f64>()).collect();
    let vals = vals.map_err(|_| {
        CliError::usage(format!(
            "{arg}: `{text}` is not a comma-separated list of numbers"
        ))
    })?;
    if vals.len() != d {
        return Err(CliError::usage(format!(
            "{arg}: expected {d} comma-separated numbers (one per dimension), got {}",
            vals.len()
        )));
    }
    if let Some(v) = vals.iter().find(|v| !v.is_finite()) {
        return Err(CliError::usage(format!(
            "{arg}: {v} is not a finite number"
        )));
    }
    Ok(vals)
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // exact values are the point of these checks
mod tests {
    use super::*;

    #[test]
    fn parses_specs() {
        let s: SpaceSpec = "torus:a=2,b=1".parse().unwrap();
        assert_eq!(s.name, "torus");
        assert_eq!(s.f64_or("a", 0.0).unwrap(), 2.0);
        assert_eq!(s.f64_or("c", 7.0).unwrap(), 7.0);
        assert!(s.check_keys(&["a"]).is_err());
        let c: SpaceSpec = "cube".parse().unwrap();
        assert!(c.params.is_empty());
        assert!("cube:d".parse::<SpaceSpec>().is_err());
        assert!("cube:d=1,d=2".parse::<SpaceSpec>().is_err());
        assert!(parse_list("--alpha", "1,2", 3).is_err());
        assert!(parse_list("--alpha", "1,x", 2).is_err());
        assert_eq!(parse_list("--alpha", "1, 2.5", 2).unwrap(), vec![1.0, 2.5]);
    }
}
