//! The agent FMU's FMI 2.0 model description and documentation notes, derived from the policy file: what
//! `agent-describe` writes when the FMU is packed, and what an FMI 3.0 instance derives its arrays from at
//! instantiation (through `model_description::fmi3`, the rule `fmi3-description` writes the 3.0 description by), so
//! that the packed descriptions and the library cannot disagree.

use crate::{load, variables, MODEL_IDENTIFIER};
use fmi_slave::logging::LOG_CATEGORIES;
use fmi_slave::Causality;

pub(crate) fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The model description and the notes of one agent FMU.
pub struct Described {
    pub xml: String,
    pub notes: String,
}

/// The FMI 2.0 model description and the notes of the agent FMU for the policy file `text`.
pub fn describe(text: &str) -> Result<Described, String> {
    let (policy, table) = load(text)?;
    let doc: serde_json::Value = serde_json::from_str(text).map_err(|e| e.to_string())?;
    let descriptions: Vec<String> = doc["observation"]["descriptions"]
        .as_array()
        .map(|a| {
            a.iter()
                .map(|d| d.as_str().unwrap_or("").to_owned())
                .collect()
        })
        .unwrap_or_default();
    let units: Vec<String> = doc["action"]["units"]
        .as_array()
        .map(|a| {
            a.iter()
                .map(|u| u.as_str().unwrap_or("1").to_owned())
                .collect()
        })
        .unwrap_or_default();
    let vehicle = &doc["fmu"];
    let agent = &policy.agent;
    let n_obs = policy.observation_variables.len();
    // A control law (auv-fmu-control-law) is described as what it is; a network's text is unchanged.
    let what = if policy.is_law() {
        format!("{agent} control law of auv-fmu (formulas distilled from the trained agent)")
    } else {
        format!("trained {agent} agent of auv-fmu (PPO, exported policy)")
    };
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str(&format!(
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"auv_agent_{agent}\" guid=\"{}\"\n  \
         description=\"The {what} for the vehicle auv_fmu {}: \
         the paper's observation vector in, the commands out\"\n  author=\"auv-fmu developers\" version=\"{}\" \
         license=\"MIT\" generationTool=\"auv-fmu {} (agent-describe)\" variableNamingConvention=\"structured\" \
         numberOfEventIndicators=\"0\">\n",
        table.guid,
        escape(vehicle["guid"].as_str().unwrap_or("")),
        env!("CARGO_PKG_VERSION"),
        env!("CARGO_PKG_VERSION"),
    ));
    x.push_str(&format!(
        "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\" needsExecutionTool=\"false\" \
         canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" \
         maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" \
         canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" \
         providesDirectionalDerivative=\"false\"/>\n"
    ));
    x.push_str(
        "  <UnitDefinitions>\n    <Unit name=\"1\"/>\n    <Unit name=\"rad\"><BaseUnit rad=\"1\"/>\
         <DisplayUnit name=\"deg\" factor=\"57.29577951308232\"/></Unit>\n  </UnitDefinitions>\n  <LogCategories>\n",
    );
    for c in LOG_CATEGORIES {
        x.push_str(&format!("    <Category name=\"{c}\"/>\n"));
    }
    x.push_str("  </LogCategories>\n  <DefaultExperiment startTime=\"0\" stopTime=\"110\" stepSize=\"0.1\"/>\n");
    // Which vehicle it was trained on and which of the vehicle's autopilots it replaces: for system writers.
    x.push_str(&format!(
        "  <VendorAnnotations>\n    <Tool name=\"auv-fmu\">\n      <Agent vehicleModelName=\"{}\" vehicleGuid=\"{}\">\n",
        escape(vehicle["modelName"].as_str().unwrap_or("")),
        escape(vehicle["guid"].as_str().unwrap_or(""))
    ));
    for (name, on) in &policy.autopilots {
        x.push_str(&format!(
            "        <VehicleParameter name=\"{}\" value=\"{on}\"/>\n",
            escape(name)
        ));
    }
    x.push_str("      </Agent>\n    </Tool>\n  </VendorAnnotations>\n  <ModelVariables>\n");
    for (i, v) in variables(&policy).iter().enumerate() {
        x.push_str(&format!("    <!-- {} -->\n", i + 1));
        if v.causality == Causality::Input {
            let d = descriptions.get(i).map_or(String::new(), |d| escape(d));
            x.push_str(&format!(
                "    <ScalarVariable name=\"{}\" valueReference=\"{}\" causality=\"input\" variability=\"continuous\" \
                 description=\"{d}; connect the vehicle's output of this name\">\n      <Real unit=\"1\" start=\"0\"/>\n    </ScalarVariable>\n",
                escape(&v.name),
                v.vr
            ));
        } else {
            let k = i - n_obs;
            let unit = units.get(k).map_or("1", String::as_str);
            let display = if unit == "rad" {
                " displayUnit=\"deg\""
            } else {
                ""
            };
            x.push_str(&format!(
                "    <ScalarVariable name=\"{}\" valueReference=\"{}\" causality=\"output\" variability=\"continuous\" \
                 initial=\"calculated\" description=\"Command for the vehicle's input {}: {} \
                 (clipped to [{}, {}]) times {} plus {}, computed from the inputs when read\">\n      \
                 <Real unit=\"{}\"{display}/>\n    </ScalarVariable>\n",
                escape(&v.name),
                v.vr,
                escape(&v.name),
                match policy.laws.get(k) {
                    Some(law) => format!("the law {}", escape(law.text())),
                    None => "the deterministic action".to_owned(),
                },
                policy.low[k],
                policy.high[k],
                policy.scale[k],
                policy.offset[k],
                escape(unit),
            ));
        }
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    let deps: Vec<String> = (1..=n_obs).map(|i| i.to_string()).collect();
    let deps = deps.join(" ");
    let n_act = policy.action_variables.len();
    for k in 0..n_act {
        x.push_str(&format!(
            "      <Unknown index=\"{}\" dependencies=\"{deps}\"/>\n",
            n_obs + k + 1
        ));
    }
    x.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for k in 0..n_act {
        x.push_str(&format!(
            "      <Unknown index=\"{}\" dependencies=\"{deps}\"/>\n",
            n_obs + k + 1
        ));
    }
    x.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");

    let switches: Vec<String> = policy
        .autopilots
        .iter()
        .map(|(k, v)| format!("<code>{}</code> = {v}", escape(k)))
        .collect();
    if policy.is_law() {
        return Ok(Described {
            xml: x,
            notes: law_notes(&policy, vehicle["guid"].as_str().unwrap_or(""), &switches),
        });
    }
    let notes = format!(
        "<h2>The agent</h2>\n<p>The {agent} agent trained with auv-fmu (PPO) for the vehicle FMU <code>auv_fmu</code> \
         with GUID <code>{}</code>: connect each input to the vehicle's output of the same name and each output to \
         the vehicle's input of the same name, and set the vehicle's {} (the autopilots it was trained beside). \
         The outputs are computed from the inputs when read (direct feedthrough), so a master that orders the \
         FMUs (vehicle, then agent) feeds the vehicle the command for its current state; a master that transfers \
         all values after every FMU has stepped (libcosim, Ecos) applies it one step later.</p>\n\
         <p>The policy is <code>resources/policy.json</code> (format auv-fmu-policy); the GUID of this FMU is made \
         from its bytes.</p>\n",
        escape(vehicle["guid"].as_str().unwrap_or("")),
        switches.join(", ")
    );
    Ok(Described { xml: x, notes })
}

/// The notes of a control law's agent FMU: what the agent's say, with the laws written out.
fn law_notes(policy: &auv_policy::Policy, vehicle_guid: &str, switches: &[String]) -> String {
    let laws: String = policy
        .laws
        .iter()
        .zip(&policy.action_variables)
        .map(|(law, a)| {
            format!(
                "<li><code>{}</code> = <code>{}</code> ({} nodes)</li>\n",
                escape(a),
                escape(law.text()),
                law.nodes()
            )
        })
        .collect();
    format!(
        "<h2>The agent</h2>\n<p>The {} control law of auv-fmu, distilled from the trained agent, for the vehicle FMU \
         <code>auv_fmu</code> with GUID <code>{}</code>: connect each input to the vehicle's output of the same name \
         and each output to the vehicle's input of the same name, and set the vehicle's {} (the autopilots the agent \
         was trained beside). The outputs are computed from the inputs when read (direct feedthrough).</p>\n\
         <p>Each output is its law's value on the inputs, clipped to its bounds, times its scale plus its offset:</p>\n\
         <ul>\n{laws}</ul>\n\
         <p>The laws are <code>resources/policy.json</code> (format auv-fmu-control-law, docs/CONTROL-LAWS.md); the \
         GUID of this FMU is made from its bytes.</p>\n",
        escape(&policy.agent),
        escape(vehicle_guid),
        switches.join(", ")
    )
}
