<?xml version="1.0" encoding="UTF-8"?>

<model trigger="i_u">

	<rule id="usermodel">
		<case>
			<condition operator="and">
				<if var="last(a_m)" value="Confirm({X})" />
				<if var="i_u" value="{X}" />
			</condition>
			<effect prob="0.7">
				<set var="a_u" value="Confirm" />
			</effect>
			<effect prob="0.2">
				<set var="a_u" value="{i_u}" />
			</effect>
		</case>
		<case>
			<condition operator="and">
				<if var="last(a_m)" value="Confirm({X})" />
				<if var="i_u" value="{X}" relation="!=" />
				<if var="i_u" value="None" relation="!=" />
			</condition>
			<effect prob="0.7">
				<set var="a_u" value="Disconfirm" />
			</effect>
			<effect prob="0.2">
				<set var="a_u" value="{i_u}" />
			</effect>
		</case>
		<case>
			<condition operator="and">
				<if var="lastMove" value="{i_u}" />
			</condition>
			<effect prob="0.3">
				<set var="a_u" value="RepeatLast" />
			</effect>
			<effect prob="0.6">
				<set var="a_u" value="{i_u}" />
			</effect>
		</case>
		<case>
			<condition operator="or">
				<if var="last(a_m)" value="AskRepeat" />
				<if var="completed-task" value="true" />
			</condition>
			<effect prob="0.9">
				<set var="a_u" value="{i_u}" />
			</effect>
		</case>
		<case>
			<condition>
				<if var="i_u" value="None" relation="!=" />
			</condition>
			<effect prob="0.9">
				<set var="a_u" value="{i_u}" />
			</effect>
		</case>
	</rule>


	<rule>
		<case>
			<condition>
				<if var="last(a_m)" value="Do(*)" />
			</condition>
			<effect prob="0.1">
				<set var="a_u" value="Stop" />
			</effect>
			<effect prob="0.1">
				<set var="a_u" value="Disconfirm" />
			</effect>
		</case>
	</rule>

</model>