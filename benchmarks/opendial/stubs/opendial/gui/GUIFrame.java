// kille's stand-in for OpenDial's GUI window, so OpenDial builds without its GUI libraries.
package opendial.gui;

import java.util.Collection;

import opendial.DialogueState;
import opendial.DialogueSystem;
import opendial.modules.Module;

public class GUIFrame implements Module {

	public GUIFrame(DialogueSystem system) {
	}

	public void start() {
	}

	public void trigger(DialogueState state, Collection<String> updatedVars) {
	}

	public void pause(boolean toPause) {
	}

	public boolean isRunning() {
		return false;
	}

	public void refresh() {
	}

	public void addComment(String comment) {
	}

	public void enableSpeech(boolean toEnable) {
	}

	public GUIMenuBar getMenu() {
		return new GUIMenuBar();
	}
}
