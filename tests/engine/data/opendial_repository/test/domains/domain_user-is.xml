<?xml version="1.0" encoding="UTF-8"?>

<model trigger="i_u" type="prediction">

	<rule id="userprediction">
		<case>
			<condition>
				<if var="a_m" value="Ground({X})" />
				<if var="i_u" value="{X}" />
			</condition>
			<effect prob="theta_7[0]">
				<set var="a_u^p" value="Confirm" />
			</effect>
			<effect prob="theta_7[1]">
				<set var="a_u^p" value="Nothing" />
			</effect>
		</case>
		<case>
			<condition>
				<if var="a_m" value="Ground({X})" />
				<if var="i_u" value="{X}" relation="!=" />
				<if var="i_u" value="None" relation="!=" />
			</condition>
			<effect prob="theta_8[0]">
				<set var="a_u^p" value="Disconfirm" />
			</effect>
			<effect prob="theta_8[1]">
				<set var="a_u^p" value="{i_u}" />
			</effect>
			<effect prob="theta_8[2]">
				<set var="a_u^p" value="Nothing" />
			</effect>
		</case>
		<case>
			<condition>
				<if var="a_m" value="Confirm({X})" />
				<if var="i_u" value="{X}" />
			</condition>
			<effect prob="theta_9[0]">
				<set var="a_u^p" value="Confirm" />
			</effect>
			<effect prob="theta_9[1]">
				<set var="a_u^p" value="{i_u}" />
			</effect>
			<effect prob="theta_9[2]">
				<set var="a_u^p" value="Nothing" />
			</effect>
		</case>
		<case>
			<condition>
				<if var="a_m" value="Confirm({X})" />
				<if var="i_u" value="{X}" relation="!=" />
				<if var="i_u" value="None" relation="!=" />
			</condition>
			<effect prob="theta_10[0]">
				<set var="a_u^p" value="Disconfirm" />
			</effect>
			<effect prob="theta_10[1]">
				<set var="a_u^p" value="Nothing" />
			</effect>
		</case>
		<case>
			<condition>
				<if var="a_m" value="Do({X})" />
				<if var="i_u" value="{X}" />
			</condition>
			<effect prob="theta_11[0]">
				<set var="a_u^p" value="RepeatLast" />
			</effect>
			<effect prob="theta_11[1]">
				<set var="a_u^p" value="{i_u}" />
			</effect>
			<effect prob="theta_11[2]">
				<set var="a_u^p" value="Nothing" />
			</effect>
		</case>
		<case>
			<condition operator="or">
				<if var="a_m" value="AskRepeat" />
				<if var="floor" value="start" />
			</condition>
			<effect prob="theta_12[0]">
				<set var="a_u^p" value="{i_u}" />
			</effect>
			<effect prob="theta_12[1]">
				<set var="a_u^p" value="Nothing" />
			</effect>
		</case>
		<case>
			<condition>
				<if var="i_u" value="None" />
			</condition>
			<effect prob="1.0">
				<set var="a_u^p" value="Nothing" />
			</effect>
		</case>
		<case>
			<effect prob="theta_13[0]">
				<set var="a_u^p" value="{i_u}" />
			</effect>
			<effect prob="theta_13[1]">
				<set var="a_u^p" value="Nothing" />
			</effect>
		</case>
	</rule>

</model>