// kille's driver for Java OpenDial: checks domains, plays scripted dialogues, times turns.
// Our own code (MIT, like kille); OpenDial itself is built from its repository by build.py.
//
//   check FILE...                  one line per file: "ok FILE" or "refused FILE :: reason"
//   run DOMAIN SCRIPT              the transcript of a scripted dialogue (see kille's tests);
//                                  values tied for most likely are all listed, joined by " || "
//   probe DOMAIN SCRIPT VAR...      the distributions of VARs after each turn
//   bench DOMAIN SCRIPT WARM RUNS  median and p90 milliseconds per user turn at steady state
//   rules N WARM RUNS              milliseconds of one update firing N rules
//   simulate DOMAIN SIMULATOR TURNS  a dialogue with OpenDial's simulated user: per turn the
//                                  system's action, the reward, the user's act and what the
//                                  system observed; then the parameters' means

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.logging.Level;
import java.util.logging.Logger;

import opendial.DialogueSystem;
import opendial.bn.distribs.IndependentDistribution;
import opendial.bn.values.Value;
import opendial.domains.Domain;
import opendial.readers.XMLDomainReader;

public class KilleDriver {

	public static void main(String[] args) throws Exception {
		Logger.getLogger("OpenDial").setLevel(Level.SEVERE);
		switch (args[0]) {
		case "check":
			for (int i = 1; i < args.length; i++) {
				check(args[i]);
			}
			break;
		case "run":
			for (String line : run(args[1], script(args[2]), true)) {
				System.out.println(line);
			}
			break;
		case "probe":
			probe(args[1], script(args[2]), java.util.Arrays.copyOfRange(args, 3, args.length));
			break;
		case "trace":
			trace(args[1], script(args[2]), Integer.parseInt(args[3]));
			break;
		case "bench":
			bench(args[1], script(args[2]), Integer.parseInt(args[3]),
					Integer.parseInt(args[4]));
			break;
		case "simulate":
			simulate(args[1], args[2], Integer.parseInt(args[3]));
			break;
		case "rules":
			rules(Integer.parseInt(args[1]), Integer.parseInt(args[2]),
					Integer.parseInt(args[3]));
			break;
		default:
			throw new IllegalArgumentException("unknown command " + args[0]);
		}
		System.exit(0);
	}

	static void check(String file) {
		try {
			XMLDomainReader.extractDomain(file);
			System.out.println("ok " + file);
		}
		catch (Throwable e) {
			String message = String.valueOf(e.getMessage()).replace('\n', ' ');
			System.out.println("refused " + file + " :: " + e.getClass().getSimpleName()
					+ ": " + message);
		}
	}

	static List<String> script(String file) throws IOException {
		List<String> lines = new ArrayList<String>();
		for (String line : Files.readAllLines(Paths.get(file))) {
			if (!line.trim().isEmpty() && !line.trim().startsWith("#")) {
				lines.add(line.trim());
			}
		}
		return lines;
	}

	/** One user turn: "text (p) ; text (p)", a text without a number has probability 1. */
	static Map<String, Double> nbest(String line) {
		Map<String, Double> table = new LinkedHashMap<String, Double>();
		for (String part : line.split(";")) {
			String text = part.trim();
			double prob = 1.0;
			int open = text.lastIndexOf('(');
			if (text.endsWith(")") && open >= 0) {
				try {
					prob = Double.parseDouble(text.substring(open + 1, text.length() - 1));
					text = text.substring(0, open).trim();
				}
				catch (NumberFormatException e) {
					prob = 1.0;
				}
			}
			table.put(text, prob);
		}
		return table;
	}

	static DialogueSystem system(String domainFile) {
		Domain domain = XMLDomainReader.extractDomain(domainFile);
		DialogueSystem system = new DialogueSystem(domain);
		system.getSettings().showGUI = false;
		system.startSystem();
		return system;
	}

	static String best(DialogueSystem system, String variable) {
		if (!system.getState().hasChanceNode(variable)) {
			return "None";
		}
		IndependentDistribution distrib = system.getContent(variable);
		double top = distrib.getProb(distrib.getBest());
		List<String> tied = new ArrayList<String>();
		for (Value value : distrib.getValues()) {
			if (distrib.getProb(value) > top - 1e-6) {
				tied.add(value.toString().replaceAll("\\s+", " ").trim());
			}
		}
		Collections.sort(tied);
		return String.join(" || ", tied);
	}

	static List<String> run(String domainFile, List<String> turns, boolean record) {
		DialogueSystem system = system(domainFile);
		String userVar = system.getSettings().userInput;
		String systemVar = system.getSettings().systemOutput;
		List<String> transcript = new ArrayList<String>();
		transcript.add("system: " + best(system, systemVar));
		for (String turn : turns) {
			system.addUserInput(nbest(turn));
			if (record) {
				transcript.add("user: " + turn);
				transcript.add("a_u: " + best(system, "a_u"));
				transcript.add("a_m: " + best(system, "a_m"));
				transcript.add("system: " + best(system, systemVar));
			}
		}
		return transcript;
	}

	/** The full distributions of some variables after each turn. */
	static void probe(String domainFile, List<String> turns, String[] variables) {
		DialogueSystem system = system(domainFile);
		for (String turn : turns) {
			system.addUserInput(nbest(turn));
			System.out.println("user: " + turn);
			for (String variable : variables) {
				String shown = system.getState().hasChanceNode(variable)
						? system.getContent(variable).toString().replaceAll("\\s+", " ")
						: "None";
				System.out.println("  " + variable + ": " + shown);
			}
		}
	}

	/** Which variables each round of the last turn processes, and a_m then. */
	static void trace(String domainFile, List<String> turns, int upto) {
		DialogueSystem system = system(domainFile);
		for (int i = 0; i < upto - 1; i++) {
			system.addUserInput(nbest(turns.get(i)));
		}
		system.attachModule(new opendial.modules.Module() {
			public void start() {
			}

			public void trigger(opendial.DialogueState state, java.util.Collection<String> vars) {
				System.out.println("round " + new java.util.TreeSet<String>(vars) + " a_m="
						+ (state.hasChanceNode("a_m") ? state.queryProb("a_m").getBest() : "-")
						+ " a_m'=" + (state.hasChanceNode("a_m'") ? "yes" : "-"));
			}

			public void pause(boolean toPause) {
			}

			public boolean isRunning() {
				return true;
			}
		});
		system.addUserInput(nbest(turns.get(upto - 1)));
	}

	/** OpenDial's Simulator on a domain, for TURNS simulated user turns (it runs in threads of
	 * its own: the driver waits until the turns are done). */
	static void simulate(String domainFile, String simulatorFile, int turns) throws Exception {
		Domain domain = XMLDomainReader.extractDomain(domainFile);
		DialogueSystem system = new DialogueSystem(domain);
		system.getSettings().showGUI = false;
		final List<String> lines = java.util.Collections.synchronizedList(new ArrayList<String>());
		final int[] done = { 0 };
		final opendial.modules.simulation.Simulator simulator =
				new opendial.modules.simulation.Simulator(system,
						XMLDomainReader.extractDomain(simulatorFile));
		final java.lang.reflect.Field simState =
				opendial.modules.simulation.Simulator.class.getDeclaredField("simulatorState");
		simState.setAccessible(true);
		final String userVar = system.getSettings().userInput;
		final String systemVar = system.getSettings().systemOutput;
		system.attachModule(new opendial.modules.Module() {
			public void start() {
			}

			public void trigger(opendial.DialogueState state, java.util.Collection<String> vars) {
				if (vars.contains(systemVar) && done[0] < turns) {
					lines.add("system: " + best(state, systemVar));
				}
				if (vars.contains(userVar) && done[0] < turns) {
					for (String var : state.getEvidence().getVariables()) {
						if (var.startsWith("R(")) {
							lines.add("reward: " + state.getEvidence().getValue(var));
						}
					}
					try {
						opendial.DialogueState sim = (opendial.DialogueState) simState.get(simulator);
						lines.add("user: " + best(sim, userVar));
					}
					catch (IllegalAccessException e) {
						throw new RuntimeException(e);
					}
					lines.add("observed: " + state.queryProb(userVar).toString().replaceAll("\\s+", " "));
					done[0]++;
				}
			}

			public void pause(boolean toPause) {
			}

			public boolean isRunning() {
				return true;
			}
		});
		system.attachModule(simulator);
		system.startSystem();
		for (int wait = 0; wait < 6000 && done[0] < turns; wait++) {
			Thread.sleep(10);
		}
		system.detachModule(opendial.modules.simulation.Simulator.class);
		Thread.sleep(200);
		synchronized (lines) {
			for (String line : lines) {
				System.out.println(line);
			}
		}
		for (String param : new java.util.TreeSet<String>(system.getState().getParameterIds())) {
			System.out.println("parameter " + param + ": "
					+ system.getContent(param).toContinuous().getFunction().getMean()[0]);
		}
	}

	static String best(opendial.DialogueState state, String variable) {
		if (!state.hasChanceNode(variable)) {
			return "None";
		}
		return state.queryProb(variable).getBest().toString();
	}

	static void bench(String domainFile, List<String> turns, int warm, int runs) {
		List<Double> times = new ArrayList<Double>();
		int done = 0;
		while (done < warm + runs) {
			DialogueSystem system = system(domainFile);
			for (String turn : turns) {
				long start = System.nanoTime();
				system.addUserInput(nbest(turn));
				double ms = (System.nanoTime() - start) / 1e6;
				if (done >= warm) {
					times.add(ms);
				}
				done++;
			}
		}
		Collections.sort(times);
		System.out.printf("median %.4f p90 %.4f turns %d%n", times.get(times.size() / 2),
				times.get((int) (times.size() * 0.9)), times.size());
	}

	/** kille's benchmark domain: n rules on u_u, rule i sets out_i to yes (0.9) when u_u
	 * contains word_i, else to no. */
	static void rules(int n, int warm, int runs) throws IOException {
		StringBuilder xml = new StringBuilder("<domain><initialstate><variable id=\"u_u\">"
				+ "<value>start</value></variable></initialstate><model trigger=\"u_u\">");
		for (int i = 0; i < n; i++) {
			xml.append("<rule id=\"r" + i + "\"><case><condition><if var=\"u_u\" value=\"word" + i
					+ "\" relation=\"contains\"/></condition><effect prob=\"0.9\"><set var=\"out" + i
					+ "\" value=\"yes\"/></effect></case><case><effect prob=\"1\"><set var=\"out" + i
					+ "\" value=\"no\"/></effect></case></rule>");
		}
		xml.append("</model></domain>");
		java.io.File file = java.io.File.createTempFile("rules", ".xml");
		file.deleteOnExit();
		Files.write(file.toPath(), xml.toString().getBytes("UTF-8"));
		DialogueSystem system = system(file.getPath());
		List<Double> times = new ArrayList<Double>();
		for (int i = 0; i < warm + runs; i++) {
			Map<String, Double> input = new LinkedHashMap<String, Double>();
			input.put("say word" + (i % n) + " now", 0.7);
			input.put("something else", 0.2);
			long start = System.nanoTime();
			system.addUserInput(input);
			double ms = (System.nanoTime() - start) / 1e6;
			if (i >= warm) {
				times.add(ms);
			}
		}
		Collections.sort(times);
		System.out.printf("median %.4f p90 %.4f turns %d%n", times.get(times.size() / 2),
				times.get((int) (times.size() * 0.9)), times.size());
	}
}
