
<domain>

<parameters>


<variable id="theta_correct">
<distrib type="gaussian">
<mean>2</mean>
<variance>5</variance>
</distrib></variable>


<variable id="theta_incorrect">
<distrib type="gaussian">
<mean>-2</mean>
<variance>5</variance>
</distrib></variable>


<variable id="theta_repeat">
<distrib type="gaussian">
<mean>0</mean>
<variance>5</variance>
</distrib></variable>

<variable id="theta_repeatpredict">
<distrib type="dirichlet">
<alpha>1</alpha>
<alpha>1</alpha>
</distrib>
</variable>

</parameters>

	<!-- A very simple NLU model for the example -->
	<model trigger="u_u">

		<rule>
			<case>
				<condition operator="or">
					<if var="u_u" value="turn * left" relation="contains" />
					<if var="u_u" value="move * left" relation="contains" />
					<if var="u_u" value="go * left" relation="contains" />
				</condition>
				<effect prob="1">
					<set var="a_u" value="Request(Left)" />
				</effect>
			</case>
		</rule>

		<rule>
			<case>
				<condition operator="or">
					<if var="u_u" value="turn * right" relation="contains" />
					<if var="u_u" value="move * right" relation="contains" />
					<if var="u_u" value="go * right" relation="contains" />
				</condition>
				<effect prob="1">
					<set var="a_u" value="Request(Right)" />
				</effect>
			</case>
		</rule>

		<rule>
			<case>
				<condition operator="or">
					<if var="u_u" value="move * forward" relation="contains" />
					<if var="u_u" value="go * forward" relation="contains" />
					<if var="u_u" value="go * straight" relation="contains" />
				</condition>
				<effect prob="1">
					<set var="a_u" value="Request(Forward)" />
				</effect>
			</case>
		</rule>

		<rule>
			<case>
				<condition operator="or">
					<if var="u_u" value="move * backward" relation="contains" />
					<if var="u_u" value="go * backward" relation="contains" />
				</condition>
				<effect prob="1">
					<set var="a_u" value="Request(Backward)" />
				</effect>
			</case>
		</rule>


		<rule>
			<case>
				<condition>
					<if var="u_u" value="stop" relation="contains" />
				</condition>
				<effect prob="1">
					<set var="a_u" value="Request(Stop)" />
				</effect>
			</case>
		</rule>

	</model>


	<!-- The action-selection model -->
	<model trigger="a_u">

		<rule id="correctornot">
			<case>
				<condition>
					<if var="a_u" value="Request({X})" />
				</condition>
				<effect util="theta_correct">
					<set var="a_m" value="Move({X})" />
				</effect>
			</case>
			<case>
				<effect util="theta_incorrect">
					<set var="a_m" value="Move(*)" />
				</effect>
			</case>
		</rule>

		<rule>
			<case>
				<effect util="theta_repeat">
					<set var="a_m" value="AskRepeat" />
				</effect>
			</case>
		</rule>

	</model>


	<!-- A very simple NLG model -->
	<model trigger="a_m">

		<rule>
			<case>
				<condition>
					<if var="a_m" value="AskRepeat" />
				</condition>
				<effect util="1">
					<set var="u_m" value="Sorry, could you repeat?" />
				</effect>
			</case>
			<case>
				<condition>
					<if var="a_m" value="Move(Stop)" />
				</condition>
				<effect util="1">
					<set var="u_m" value="OK, stopping now" />
				</effect>
			</case>
			<case>
				<condition>
					<if var="a_m" value="Move({X})" />
				</condition>
				<effect util="1">
					<set var="u_m" value="OK, moving {X}" />
				</effect>
			</case>
		</rule>

	</model>


	<!-- A prediction model for the next user dialogue act -->
	<model trigger="a_m">

		<rule>
			<case>
				<condition>
					<if var="a_m" value="AskRepeat" />
				</condition>
				<effect prob="theta_repeatpredict[0]">
					<set var="a_u^p" value="{a_u}" />
				</effect>
			</case>
		</rule>
	</model>

</domain>