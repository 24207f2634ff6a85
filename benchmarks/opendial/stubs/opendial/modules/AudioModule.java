// kille's stand-in for OpenDial's audio module (no sound devices are used).
package opendial.modules;

import java.util.Collection;

import opendial.DialogueState;
import opendial.DialogueSystem;

public class AudioModule implements Module {

	public AudioModule(DialogueSystem system) {
	}

	public void start() {
		throw new RuntimeException("no audio in this build");
	}

	public void trigger(DialogueState state, Collection<String> updatedVars) {
	}

	public void pause(boolean toPause) {
	}

	public boolean isRunning() {
		return false;
	}

	public void activateVAD(boolean activate) {
	}
}
