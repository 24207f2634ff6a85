<?xml version="1.0" encoding="UTF-8"?>

<model trigger="u_u">

	<rule>
		<case>
			<condition operator="or">
				<if var="u_u" value="forward" relation="contains" />
				<if var="u_u" value="forwards" relation="contains" />
				<if var="u_u" value="straight" relation="contains" />
			</condition>
			<effect>
				<set var="a_u^t" value="Move(Forward)" />
			</effect>
		</case>
	</rule>

	<rule>
		<case>
			<condition operator="or">
				<if var="u_u" value="backward" relation="contains" />
				<if var="u_u" value="backwards" relation="contains" />
				<and>
					<if var="u_u" value="back" relation="contains" />
					<if var="u_u" value="turn" relation="!contains" />
				</and>
			</condition>
			<effect>
				<set var="a_u^t" value="Move(Backward)" />
			</effect>
		</case>
	</rule>

	<rule>
		<case>
			<condition operator="or">
				<if var="u_u" value="left" relation="contains" />
			</condition>
			<effect>
				<set var="a_u^t" value="Move(Left)" />
			</effect>
		</case>
	</rule>

	<rule>
		<case>
			<condition operator="or">
				<if var="u_u" value="go * right" relation="contains" />
				<if var="u_u" value="turn * right" relation="contains" />
				<if var="u_u" value="move * right" relation="contains" />
				<if var="u_u" value="rotate * right" relation="contains" />
			</condition>
			<effect>
				<set var="a_u^t" value="Move(Right)" />
			</effect>
		</case>
	</rule>


	<rule>
		<case>
			<condition operator="or">
				<if var="u_u" value="turn back" relation="contains" />
				<if var="u_u" value="turn around" relation="contains" />
				<if var="u_u" value="one hundred eighty degrees" relation="contains" />
				<if var="u_u" value="u turn" relation="contains" />
			</condition>
			<effect>
				<set var="a_u^t" value="Move(Turn)" />
			</effect>
		</case>
	</rule>

	<rule>
		<case>
			<condition operator="or">
				<if var="u_u" value="pick up {X}" relation="contains" />
				<if var="u_u" value="pick {X} up" relation="contains" />
				<if var="u_u" value="take {X}" relation="contains" />
				<if var="u_u" value="grasp {X}" relation="contains" />
			</condition>
			<effect>
				<set var="a_u^t" value="PickUp({X})" />
			</effect>
		</case>
	</rule>


	<rule>
		<case>
			<condition operator="or">
				<if var="u_u" value="release" relation="contains" />
				<if var="u_u" value="put * down" relation="contains" />
				<if var="u_u" value="put * on the floor" relation="contains" />
				<if var="u_u" value="put * on the table" relation="contains" />
			</condition>
			<effect>
				<set var="a_u^t" value="Release" />
			</effect>
		</case>
	</rule>

	<rule id="whatdoyousee">
		<case>
			<condition operator="or">
				<if var="u_u" value="what * you see" relation="contains" />
				<if var="u_u" value="what * you perceive" relation="contains" />
			</condition>
			<effect>
				<set var="a_u^t" value="WhatDoYouSee" />
			</effect>
		</case>
	</rule>

	<rule>
		<case>
			<condition operator="or">
				<if var="u_u" value="you see {X}" relation="contains" />
				<if var="u_u" value="you perceive {X}" relation="contains" />
			</condition>
			<effect>
				<set var="a_u^t" value="DoYouSee({X})" />
			</effect>
		</case>
	</rule>

	<rule>
		<case>
			<condition operator="or">
				<if var="u_u" value="yes" relation="contains" />
				<if var="u_u" value="exactly" relation="contains" />
				<if var="u_u" value="correct" relation="contains" />
			</condition>
			<effect>
				<set var="a_u^t" value="Confirm" />
			</effect>
		</case>
	</rule>

	<rule>
		<case>
			<condition operator="or">
				<if var="u_u" value="thanks" relation="contains" />
				<if var="u_u" value="thank you" relation="contains" />
				<if var="u_u" value="thank you" relation="contains" />
				<if var="u_u" value="correct" relation="contains" />
				<if var="u_u" value="perfect" relation="contains" />
				<if var="u_u" value="great" relation="contains" />
				<and>
					<if var="u_u" value="right" relation="contains" />
					<if var="u_u" value="turn" relation="!contains" />
					<if var="u_u" value="rotate" relation="!contains" />
					<if var="u_u" value="move" relation="!contains" />
					<if var="u_u" value="go" relation="!contains" />
				</and>
				<if var="u_u" value="ok" relation="contains" />
				<if var="u_u" value="good" relation="contains" />
			</condition>
			<effect>
				<set var="a_u^t" value="Grounding" />
			</effect>
		</case>
	</rule>

	<rule>
		<case>
			<condition operator="or">
				<if var="u_u" value="no" relation="contains" />
				<if var="u_u" value="wrong" relation="contains" />
				<if var="u_u" value="incorrect" relation="contains" />
			</condition>
			<effect>
				<set var="a_u^t" value="Disconfirm" />
			</effect>
		</case>
	</rule>


	<rule>
		<case>
			<condition operator="or">
				<if var="u_u" value="once more" relation="contains" />
				<if var="u_u" value="one more time" relation="contains" />
				<if var="u_u" value="repeat" relation="contains" />
				<if var="u_u" value="again" relation="contains" />
			</condition>
			<effect>
				<set var="a_u^t" value="RepeatLast" />
			</effect>
		</case>
	</rule>


	<rule>
		<case>
			<condition operator="or">
				<if var="u_u" value="hi" relation="contains" />
				<if var="u_u" value="hello" relation="contains" />
				<if var="u_u" value="good evening" relation="contains" />
				<if var="u_u" value="good afternoon" relation="contains" />
				<if var="u_u" value="good morning" relation="contains" />
			</condition>
			<effect>
				<set var="a_u^t" value="Greeting" />
			</effect>
		</case>
	</rule>

	<rule>
		<case>
			<condition operator="or">
				<if var="u_u" value="bye" relation="contains" />
				<if var="u_u" value="goodbye" relation="contains" />
			</condition>
			<effect>
				<set var="a_u^t" value="Closing" />
			</effect>
		</case>
	</rule>


	<rule>
		<case>
			<condition operator="or">
				<if var="u_u" value="your name" relation="contains" />
			</condition>
			<effect>
				<set var="a_u^t" value="Ask(Name)" />
			</effect>
		</case>
	</rule>


	<rule>
		<case>
			<condition operator="or">
				<if var="u_u" value="stop" relation="contains" />
			</condition>
			<effect>
				<set var="a_u^t" value="Stop" />
			</effect>
		</case>
	</rule>

	<rule>
		<case>
			<effect>
				<clear var="a_u^t" />
			</effect>
		</case>
	</rule>


</model>
