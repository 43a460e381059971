<?xml version="1.0" encoding="UTF-8" standalone="no" ?>
<case date="24-12-2026 16:37:02" app="GenCase v5.4.354.01 (07-04-2025)">
    <casedef>
        <constantsdef>
            <lattice bound="1" fluid="1" />
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />%Not used for liquid-gas flows. Set in the properties section for each material.
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />%Not used for liquid-gas flows.
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />%Not used for liquid-gas flows. Set in the properties section for each material.
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />%Not used for liquid-gas flows.
            <coefsound value="2" comment="Coefficient to multiply speedsystem" />%Not used for liquid-gas flows.
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />%Not used for liquid-gas flows. Set in the properties section for each material.
            <coefh value="0.92" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.1" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="50" fluidcount="50" />
        <geometry>
            <definition dp="0.001">
                <pointmin x="-5" y="0.0" z="-2" />
                <pointmax x="2.5" y="0.0" z="2" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <!-- Water -->
                    <setmkfluid mk="0" name="Water" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.52" y="0.0" z="-0.25" />
                        <size x="0.38" y="0.0" z="0.15" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.136" y="0.0" z="-0.25" />
                        <size x="0.656" y="0.0" z="0.038" />
                    </drawbox>
                    <shapeout file="Water" />
                    <!-- Gate -->
                    <setmkbound mk="1" name="Gate" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.140" y="-1" z="-0.25" />
                        <size x="0.003" y="2" z="0.15" />
                    </drawbox>
                    <shapeout file="Gate" />
                    <!-- Wall -->
                    <setmkbound mk="0" name="Wall" />
                    <drawbox>
                        <boxfill>all</boxfill>
                        <point x="-0.52" y="-1" z="-0.25" />
                        <size x="1.04" y="2" z="0.3" />
                    </drawbox>
                    <shapeout file="Wall" />
                    <!-- Air -->
                    <setmkfluid mk="1" name="Air" />
                    <fillvoidpoint x="-0.4" y="0" z="0" />
                    <!-- Wall (more layers) -->
                    <setmkbound mk="0" name="Wall" />
                    <redrawnear times="3" targettp="void" bordertp="bound" />
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="1">
                <begin mov="1" start="0" finish="0.1" />
                <mvrect id="1" duration="10">
                    <vel x="0" y="0" z="1.5" />
                </mvrect>
            </objreal>
        </motion>
        <properties>%Material properties for liquid-gas flows are set here.
            <links>
                <link mkbound="0" property="water" />
                <link mkbound="1" property="air" />
                <link mkfluid="0" property="water" />
                <link mkfluid="1" property="air" />
            </links>
            <property name="water">
                <rhop0 value="1000" />
                <gamma value="7" />
                <cs0 value="25" />
                <visco value="0.01" />
                <phasetype value="0" />
                <surfcoef value="0" />
            </property>
            <property name="air">
                <rhop0 value="1.18" />
                <gamma value="1.4" />
                <cs0 value="250" />
                <visco value="0.01" />
                <phasetype value="1" />
                <surfcoef value="0" />
            </property>
        </properties>
    </casedef>
    <execution>
        <parameters>
            <parameter key="PosDouble" value="1" comment="**DEPRECATED** Precision in particle interaction 0:Simple, 1:Double, 2:Uses and saves double (default=0)" />
            <parameter key="FlowType" value="2" comment="Select Single-phase (1) or multi-phase flow(2)" />
            <parameter key="StepAlgorithm" value="1" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.0" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="1" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DeltaSPH" value="0.1" comment="**DEPRECATED** DeltaSPH value, 0.1 is the typical value, with 0 disabled (default=0)" />
            <parameter key="Shifting" value="3" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-6" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="1.5" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="MPCoefficient" value="0.1" comment="Colagrossi and Landrini multiphase coefficient." />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM (default=1)" />
            <parameter key="#FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="#CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0.00001" comment="Initial time step (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0.00000001" comment="Minimum time step (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="#DtFixed" value="DtFixed.dat" comment="Dt values are loaded from file (default=disabled)" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="0.7" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" comment="Time out data" units_comment="seconds" />
            <parameter key="IncZ" value="0" comment="**DEPRECATED** Increase of Z+" units_comment="decimal" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="0" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="321429" nb="11368" nbf="10768" mkboundfirst="51" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-0.523" y="0" z="-0.253" />
                    <posmax x="0.523" y="0" z="0.053" />
                </positions>
                <fixed count="10768" id="0-10767" mkcount="1" mkvalues="51" />
                <moving count="600" id="10768-11367" mkcount="1" mkvalues="52" />
                <fluid count="310061" id="11368-321428" mkcount="2" mkvalues="1-2" />
            </_summary>
            <fixed mkbound="0" mk="51" begin="0" count="10768" property="water" />
            <moving mkbound="1" mk="52" begin="10768" count="600" property="air" refmotion="0" />
            <fluid mkfluid="0" mk="1" begin="11368" count="81778" property="water" />
            <fluid mkfluid="1" mk="2" begin="93146" count="228283" property="air" />
            <properties>
                <links>
                    <link mk="1,51" property="water" />
                    <link mk="2,52" property="air" />
                </links>
                <property name="water">
                    <rhop0 value="1000" />
                    <gamma value="7" />
                    <cs0 value="25" />
                    <visco value="0.01" />
                    <phasetype value="0" />
                    <surfcoef value="0" />
                </property>
                <property name="air">
                    <rhop0 value="1.18" />
                    <gamma value="1.4" />
                    <cs0 value="250" />
                    <visco value="0.01" />
                    <phasetype value="1" />
                    <surfcoef value="0" />
                </property>
            </properties>
        </particles>
        <constants>
            <data2d value="true" />
            <data2dposy value="0" units_comment="metres (m)" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.1" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.001" units_comment="metres (m)" />
            <h value="0.0013010764774" units_comment="metres (m)" />
            <b value="41902.714286" units_comment="Pascal (Pa)" />
            <massbound value="0.001" units_comment="kg" />
            <massfluid value="0.001" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" finish="0.1" />
                <mvrect id="1" duration="10">
                    <vel x="0" y="0" z="1.5" units_comment="m/s" />
                </mvrect>
            </objreal>
        </motion>
        <vtkout mkboundfirst="51" mkfluidfirst="1">
            <vtkfile name="09_LiquidGasWetDambreak_Gate_Actual.vtk" mk="52" mkbound="1" />
            <vtkfile name="09_LiquidGasWetDambreak_Wall_Actual.vtk" mk="51" mkbound="0" />
        </vtkout>
    </execution>
</case>
